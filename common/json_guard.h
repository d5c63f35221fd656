#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace povbench {

// The deepest nesting of arrays and objects a povbench JSON input may have.
// Every format nests fewer than 10 levels; the limit keeps recursive code
// (copies, dumps, destruction) far from the stack's end.
inline constexpr size_t kMaxJsonDepth = 100;

// What is structurally wrong with a JSON text that a JSON parser accepts
// but povbench must not: nesting deeper than kMaxJsonDepth, or a key given
// twice in one object (the parser would silently keep the last). Returns
// the byte offset of the problem and the problem, or nullopt. Runs before
// parsing, in one pass; it ignores syntax errors, which the parser reports.
struct JsonProblem {
  size_t byte = 0;
  std::string problem;
};
std::optional<JsonProblem> FindJsonStructureProblem(const std::string& text);

}  // namespace povbench
