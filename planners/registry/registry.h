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
  // Takes values resolved against `params` (ResolveParams); throws
  // ParamError when they do not make a valid config.
  std::function<std::unique_ptr<Planner>(const ParamValues&,
                                         const PlannerContext&)>
      create;
  std::string origin = "built-in";  // Or the plugin's path.
  // The variants a suite made from a bare scenario file runs; the first
  // names a suite's entries of this type that have no name. Empty: one
  // variant named as the type, with the defaults.
  std::vector<VariantSpec> default_variants;

  // default_variants, or the one named as the type.
  std::vector<VariantSpec> DefaultVariants() const;
  // The name of a suite entry of this type without a name.
  std::string DefaultVariantName() const;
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
