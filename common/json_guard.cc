#include "common/json_guard.h"

#include <set>
#include <string_view>
#include <vector>

namespace povbench {
namespace {

// An open array or object: for objects, the keys seen so far and whether
// the next string is a key (after `{` or `,`).
struct Frame {
  bool object = false;
  bool expect_key = false;
  std::set<std::string_view> keys;
};

// The end (one past the closing quote) of the string starting at `begin`,
// or text.size() when it is not closed.
size_t StringEnd(const std::string& text, size_t begin) {
  for (size_t i = begin + 1; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;
    } else if (text[i] == '"') {
      return i + 1;
    }
  }
  return text.size();
}

std::string Quoted(std::string_view key) {
  constexpr size_t kShown = 60;
  return "\"" + std::string(key.substr(0, kShown)) +
         (key.size() > kShown ? "...\"" : "\"");
}

}  // namespace

std::optional<JsonProblem> FindJsonStructureProblem(const std::string& text) {
  std::vector<Frame> open;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      const size_t end = StringEnd(text, i);
      if (!open.empty() && open.back().object && open.back().expect_key) {
        // Keys compare as written (escapes not decoded): a duplicate spelt
        // differently is left to the parser, which keeps the last.
        const std::string_view key(text.data() + i + 1,
                                   end - i - (end < text.size() ? 2 : 1));
        if (!open.back().keys.insert(key).second) {
          return JsonProblem{i, "duplicate key " + Quoted(key) +
                                    " (an object names each key once)"};
        }
        open.back().expect_key = false;
      }
      i = end - 1;
    } else if (c == '{' || c == '[') {
      if (open.size() >= kMaxJsonDepth) {
        return JsonProblem{i, "nested deeper than " +
                                  std::to_string(kMaxJsonDepth) + " levels"};
      }
      open.push_back({c == '{', c == '{', {}});
    } else if (c == '}' || c == ']') {
      if (!open.empty()) {
        open.pop_back();
      }
    } else if (c == ',' && !open.empty() && open.back().object) {
      open.back().expect_key = true;
    }
  }
  return std::nullopt;
}

}  // namespace povbench
