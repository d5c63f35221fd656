#pragma once

#include <vector>

#include "planners/api/config_table.h"
#include "planners/api/planner.h"
#include "planners/dwa/dwa_core.h"
#include "planners/motion/point_memory.h"
#include "planners/vision/mask_filter.h"

namespace povbench {

// i-DWA's parameters: the DWA core's with i-DWA's own tuning
// (planners/idwa/README.md): on image obstacles that vanish beyond the
// depth range and at the edges of the view, speed pays more and clearance
// less than for the full-knowledge DWA.
struct IdwaConfig {
  dwa::DwaConfig dwa{.sim_time = 1.5,
                     .heading_weight = 0.2,
                     .clearance_weight = 0.1,
                     .velocity_weight = 1.0};
  MaskFilterConfig mask;
  // s obstacle points that left the view are remembered.
  double memory = 0.0;  // s; an addition (i-dwa+), off in the paper's

  static const ConfigTable<IdwaConfig>& Table();
  void Validate() const { Table().Check(*this); }
};

// i-DWA, the paper's baseline: the DWA core on obstacle points from the
// navigability image's horizon and the depth image (image_obstacles.h).
// Same limits, same goal information and the same mask as POVNav. See
// planners/idwa/README.md for the parameters and how they were chosen.
class IdwaPlanner : public Planner {
 public:
  using Config = IdwaConfig;

  // Throws ParamError when `config` does not validate.
  IdwaPlanner(const Config& config, const PlannerContext& context);
  static std::vector<VariantSpec> DefaultVariants();

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  PlannerContext context_;
  Config config_;
  dwa::DwaCritics critics_;
  // Remembered points within this range: what the robot turns past.
  static constexpr double kMemoryRange = 2.0;
  motion::PointMemory memory_;
  MaskFilter mask_filter_;
  std::vector<int> psi_;
};

}  // namespace povbench
