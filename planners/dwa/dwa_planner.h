#pragma once

#include <vector>

#include "planners/api/config_table.h"
#include "planners/api/planner.h"
#include "planners/dwa/dwa_core.h"

namespace povbench {

// The full-knowledge DWA's parameters: the DWA core's, with its own
// weights, and the radius within which it knows the obstacles.
struct DwaFullConfig {
  dwa::DwaConfig dwa;
  double radius = 6.0;  // m, by default the camera's depth range

  static const ConfigTable<DwaFullConfig>& Table();
  void Validate() const { Table().Check(*this); }
};

// The full-knowledge DWA: the same DWA core as i-DWA, fed the true obstacle
// geometry within `radius` of the robot (a reference planner: it tells how
// far a vision-only planner is from one that knows the map).
class DwaPlanner : public Planner {
 public:
  using Config = DwaFullConfig;

  // Throws ParamError when `config` does not validate.
  DwaPlanner(const Config& config, const PlannerContext& context);
  static std::vector<VariantSpec> DefaultVariants();

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  PlannerContext context_;
  Config config_;
  dwa::DwaCritics critics_;
};

}  // namespace povbench
