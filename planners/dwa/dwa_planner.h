#pragma once

#include <vector>

#include "planners/api/planner.h"
#include "planners/dwa/dwa_core.h"
#include "planners/dwa/dwa_params.h"

namespace povbench {

// The full-knowledge DWA: the same DWA core as i-DWA, fed the true obstacle
// geometry within `radius` of the robot (a reference planner: it tells how
// far a vision-only planner is from one that knows the map).
class DwaPlanner : public Planner {
 public:
  DwaPlanner(const ParamValues& params, const PlannerContext& context);
  static std::vector<ParamSpec> Params();

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  PlannerContext context_;
  dwa::DwaConfig config_;
  double radius_;
};

}  // namespace povbench
