#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/api/params.h"
#include "planners/api/planner.h"

namespace povbench {

struct PlannerInfo {
  std::string type;
  std::string description;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Planner>(const ParamValues&,
                                         const PlannerContext&)>
      create;
  std::string origin = "built-in";  // Or the plugin's path.
};

// The planners a run can use, by type name: a value, not a global. Start
// from WithBuiltins() (the one table of built-in planners) and add plugins.
class PlannerRegistry {
 public:
  static PlannerRegistry WithBuiltins();

  // Throws std::invalid_argument when the type is already registered.
  void Add(PlannerInfo info);
  // Loads a plugin library and registers its planners. Throws InputError
  // naming the library: not loadable, missing entry points, another ABI
  // version, or a type that is already registered.
  void LoadPlugin(const std::string& path);

  const PlannerInfo* Find(const std::string& type) const;
  // Throws InputError (file, place) naming the unknown type and the known.
  const PlannerInfo& Get(const std::string& type, const std::string& file,
                         const std::string& place) const;
  const std::vector<PlannerInfo>& planners() const { return planners_; }

 private:
  std::vector<PlannerInfo> planners_;
};

}  // namespace povbench
