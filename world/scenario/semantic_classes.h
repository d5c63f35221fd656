#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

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

// A class a scenario declares itself (`classes`, docs/formats.md): a
// scenario describes the user's world, which may hold a "pillar" or a
// "crate" no built-in class names.
struct DeclaredClass {
  std::string name;
  std::array<uint8_t, 3> rgb{128, 128, 128};
  bool navigable = false;  // In the default navigable set.
};

// Declared classes take ids from here on, in declaration order; the
// built-in table may grow below it without renumbering anyone.
inline constexpr uint8_t kFirstDeclaredClass = 64;

// The classes one scenario may use: the built-in ones and its declared
// ones. Unknown ids read as sky, like ClassById.
class ClassSet {
 public:
  ClassSet() = default;
  explicit ClassSet(std::vector<DeclaredClass> declared)
      : declared_(std::move(declared)) {}

  std::optional<uint8_t> Find(std::string_view name) const;
  std::string Name(uint8_t id) const;
  std::array<uint8_t, 3> Rgb(uint8_t id) const;
  std::string KnownNames() const;  // Built-in, then declared.
  const std::vector<DeclaredClass>& declared() const { return declared_; }

 private:
  const DeclaredClass* Declared(uint8_t id) const;

  std::vector<DeclaredClass> declared_;
};

// Navigability per class id (index = id), from a set of navigable names.
using NavigableTable = std::array<bool, 256>;

}  // namespace povbench
