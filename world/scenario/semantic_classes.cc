#include "world/scenario/semantic_classes.h"

namespace povbench {
namespace {

// Colours loosely follow common outdoor segmentation palettes; the ground
// classes are light, the obstacles saturated, so they are told apart at a
// glance.
constexpr SemanticClass kClasses[] = {
    {0, "sky", {135, 200, 240}},     {1, "grass", {110, 180, 70}},
    {2, "road", {128, 128, 128}},    {3, "snow", {235, 240, 250}},
    {4, "mulch", {150, 100, 60}},    {5, "dirt", {180, 140, 100}},
    {6, "trail", {210, 180, 130}},   {7, "gravel", {175, 165, 155}},
    {8, "sand", {230, 210, 150}},    {9, "floor", {205, 195, 175}},
    {10, "water", {40, 100, 210}},   {11, "tree", {100, 60, 25}},
    {12, "rock", {85, 75, 110}},     {13, "bush", {30, 110, 60}},
    {14, "building", {190, 80, 60}}, {15, "wall", {200, 40, 40}},
    {16, "car", {30, 40, 200}},      {17, "person", {240, 30, 180}},
    {18, "cart", {255, 140, 0}},     {19, "pole", {250, 220, 0}},
    {20, "fence", {120, 0, 90}},
};

}  // namespace

std::span<const SemanticClass> SemanticClasses() {
  return kClasses;
}

std::optional<uint8_t> FindClassId(std::string_view name) {
  for (const SemanticClass& c : kClasses) {
    if (c.name == name) {
      return c.id;
    }
  }
  return std::nullopt;
}

const SemanticClass& ClassById(uint8_t id) {
  return id < std::size(kClasses) ? kClasses[id] : kClasses[kSkyClass];
}

std::string KnownClassNames() {
  std::string names;
  for (const SemanticClass& c : kClasses) {
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  return names;
}

const DeclaredClass* ClassSet::Declared(uint8_t id) const {
  const size_t k = static_cast<size_t>(id) - kFirstDeclaredClass;
  return id >= kFirstDeclaredClass && k < declared_.size() ? &declared_[k]
                                                           : nullptr;
}

std::optional<uint8_t> ClassSet::Find(std::string_view name) const {
  if (const auto id = FindClassId(name)) {
    return id;
  }
  for (size_t k = 0; k < declared_.size(); ++k) {
    if (declared_[k].name == name) {
      return static_cast<uint8_t>(kFirstDeclaredClass + k);
    }
  }
  return std::nullopt;
}

std::string ClassSet::Name(uint8_t id) const {
  const DeclaredClass* d = Declared(id);
  return d ? d->name : std::string(ClassById(id).name);
}

std::array<uint8_t, 3> ClassSet::Rgb(uint8_t id) const {
  const DeclaredClass* d = Declared(id);
  return d ? d->rgb : ClassById(id).rgb;
}

std::string ClassSet::KnownNames() const {
  std::string names = KnownClassNames();
  for (const DeclaredClass& d : declared_) {
    names += ", " + d.name;
  }
  return names;
}

}  // namespace povbench
