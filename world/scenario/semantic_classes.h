#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace povbench {

// The semantic classes a label image can hold. Ids are fixed (they are the
// pixel values of label images and appear in recorded frames), so new
// classes are appended, never renumbered. Any class may be ground or an
// obstacle; navigability comes only from a scenario's navigable set.
struct SemanticClass {
  uint8_t id;
  std::string_view name;
  std::array<uint8_t, 3> rgb;  // Colour in labels.png and renders.
};

inline constexpr uint8_t kSkyClass = 0;

std::span<const SemanticClass> SemanticClasses();
std::optional<uint8_t> FindClassId(std::string_view name);
const SemanticClass& ClassById(uint8_t id);  // Unknown ids give "sky".
std::string KnownClassNames();               // "sky, grass, ...", for errors.

// Navigability per class id (index = id), from a set of navigable names.
using NavigableTable = std::array<bool, 256>;

}  // namespace povbench
