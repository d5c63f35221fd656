#pragma once

#include "planners/api/config_table.h"
#include "planners/vision/mask_filter.h"

namespace povbench {

// POVNav's variants, for ablations:
//   full        the paper's planner: Pareto set -> HOG -> visual path
//   no_pareto   the HOG over all of I^N (every reachable navigable pixel)
//   pog         steer straight at the POG (no HOG, no path)
//   hog_direct  steer straight at the HOG, without the path
enum class PovNavVariant { kFull, kNoPareto, kPog, kHogDirect };

// POVNav's parameters; Table() documents each (see also
// planners/povnav/README.md). Distances in metres become the paper's
// pixel proximities through the camera's calibration.
struct PovNavConfig {
  PovNavVariant variant = PovNavVariant::kFull;
  double w1 = 1.0;
  double w2 = 2.0;
  double w_persist = 0.5;
  double footprint_margin = 0.30;  // m
  MaskFilterConfig mask;
  int max_shift = 3;
  double lookahead = 1.5;    // m
  double lambda0 = 2.5;      // m
  double lambda_stop = 1.0;  // m
  double min_subgoal = 1.5;  // m
  double phi_stop = 1.5;     // rad
  double k_p = 0.8;          // 1/s
  double k_d = 0.2;
  double tau = 0.2;              // s
  double min_turn_radius = 0.0;  // m
  bool safety = true;
  double safety_horizon = 1.5;     // s
  double safety_memory = 10.0;     // s
  double speed = 1.0;              // fraction of v_max
  double turn_rate = 0.8;          // fraction of omega_max
  double final_approach = 2.5;     // m
  double behind_hysteresis = 0.6;  // rad

  static const ConfigTable<PovNavConfig>& Table();
  // Throws ParamError naming the first field out of its range.
  void Validate() const { Table().Check(*this); }
};

}  // namespace povbench
