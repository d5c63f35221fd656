#include "planners/registry/registry.h"

#include <stdexcept>

#include "common/input_error.h"
#include "planners/registry/builtin_planners.h"
#include "planners/registry/plugin_loader.h"

namespace povbench {

std::vector<VariantSpec> PlannerInfo::DefaultVariants() const {
  if (default_variants.empty()) {
    return {{type}};
  }
  return default_variants;
}

std::string PlannerInfo::DefaultVariantName() const {
  return DefaultVariants().front().name;
}

PlannerRegistry PlannerRegistry::WithBuiltins() {
  PlannerRegistry registry;
  for (PlannerInfo& info : BuiltinPlanners()) {
    registry.Add(std::move(info));
  }
  return registry;
}

void PlannerRegistry::Add(PlannerInfo info) {
  if (Find(info.type) != nullptr) {
    throw std::invalid_argument("planner type \"" + info.type +
                                "\" is already registered");
  }
  planners_.push_back(std::move(info));
}

void PlannerRegistry::LoadPlugin(const std::string& path) {
  for (PlannerInfo& info : LoadPluginPlanners(path)) {
    if (Find(info.type) != nullptr) {
      throw InputError(
          path, "", "planner type \"" + info.type + "\" is already registered");
    }
    planners_.push_back(std::move(info));
  }
}

const PlannerInfo* PlannerRegistry::Find(const std::string& type) const {
  for (const PlannerInfo& info : planners_) {
    if (info.type == type) {
      return &info;
    }
  }
  return nullptr;
}

const PlannerInfo& PlannerRegistry::Get(const std::string& type,
                                        const std::string& file,
                                        const std::string& place) const {
  if (const PlannerInfo* info = Find(type)) {
    return *info;
  }
  std::string known;
  for (const PlannerInfo& info : planners_) {
    known += (known.empty() ? "" : ", ") + info.type;
  }
  throw InputError(file, place,
                   "unknown planner \"" + type + "\" (known: " + known + ")");
}

}  // namespace povbench
