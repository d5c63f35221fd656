#pragma once

#include <vector>

#include "planners/api/planner.h"
#include "planners/dwa/dwa_core.h"
#include "planners/motion/point_memory.h"
#include "planners/vision/mask_filter.h"

namespace povbench {

// i-DWA, the paper's baseline: the DWA core on obstacle points from the
// navigability image's horizon and the depth image (image_obstacles.h).
// Same limits, same goal information and the same mask as POVNav. See
// planners/idwa/README.md for the parameters and how they were chosen.
class IdwaPlanner : public Planner {
 public:
  IdwaPlanner(const ParamValues& params, const PlannerContext& context);
  static std::vector<ParamSpec> Params();

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  PlannerContext context_;
  dwa::DwaConfig config_;
  // Remembered points within this range: what the robot turns past.
  static constexpr double kMemoryRange = 2.0;
  motion::PointMemory memory_;
  MaskFilter mask_filter_;
  std::vector<int> psi_;
};

}  // namespace povbench
