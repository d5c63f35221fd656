#pragma once

#include "planners/api/config_table.h"
#include "planners/povnav/authors/authors_config.h"
#include "planners/vision/mask_filter.h"

namespace povbench {

// POVNav's variants: the paper's reading, the other fair readings of it
// (planners/povnav/README.md argues each against the paper's sentences),
// and ablations:
//   full              the paper: eq. 5's HOG over the whole horizon's
//                     Pareto set; the visual path runs through the
//                     footprint-safe region toward it, ending at the
//                     reachable pixel nearest the HOG when the HOG itself
//                     is out of reach
//   reachable_member  the HOG is the best-scoring Pareto member whose own
//                     horizon pixel a footprint-safe path reaches (the
//                     rule povnav followed before)
//   no_pareto         eq. 5's argmin over all of I^N, no Pareto step; the
//                     path as in `full`
//   pog               steer straight at the POG (no HOG, no path)
//   hog_direct        steer straight at the HOG, without the path
//   authors           the algorithm of the authors' public code instead
//                     (planners/povnav/authors/README.md; its authors_*
//                     parameters, and only those, apply)
enum class PovNavVariant {
  kFull,
  kReachableMember,
  kNoPareto,
  kPog,
  kHogDirect,
  kAuthors
};

// POVNav's parameters; Table() documents each (see also
// planners/povnav/README.md). Distances in metres become the paper's
// pixel proximities through the camera's calibration. The defaults are the
// paper's planner: every povbench addition is off (a test pins it); the
// variant `povnav+` (PovNavPlanner::DefaultVariants) switches them on.
struct PovNavConfig {
  PovNavVariant variant = PovNavVariant::kFull;
  double w1 = 1.0;
  double w2 = 1.0;
  double footprint_margin = 0.30;  // m
  MaskFilterConfig mask;
  int max_shift = 3;
  double lookahead = 1.5;    // m
  double lambda0 = 2.5;      // m
  double lambda_stop = 0.0;  // m; 0: the image's bottom edge
  double k_p = 0.4;          // 1/s
  double k_d = 0.2;
  double tau = 0.2;  // s
  // The speed profile (the authors' code): at most max_speed, and at most
  // goal_speed_gain times the distance to the goal.
  double max_speed = 0.5;        // m/s
  double goal_speed_gain = 0.4;  // 1/s; 0: off
  double speed = 1.0;            // fraction of v_max
  double turn_rate = 0.8;        // fraction of omega_max

  // povbench's additions, each off by default (the paper's planner).
  double w_persist = 0.0;          // HOG persistence
  double min_subgoal = 0.0;        // m; 0: any horizon pixel is a sub-goal
  bool feasible_pareto = false;    // The decision space: feasible pixels only
  bool servo_jacobian = false;     // calibrated interaction term in omega
  double phi_stop = 0.0;           // rad; 0: v does not slow with |phi|
  double min_turn_radius = 0.0;    // m; 0: off
  double behind_hysteresis = 0.0;  // rad; 0: no latch
  bool blocked_turn = false;       // side rule and latch when blocked
  bool safety = false;             // the safety governor
  double safety_horizon = 1.5;     // s
  double safety_memory = 0.0;      // s
  double final_approach = 0.0;     // m; 0: off

  // The variant `authors`' own parameters.
  AuthorsConfig authors;

  static const ConfigTable<PovNavConfig>& Table();
  // Throws ParamError naming the first field out of its range.
  void Validate() const { Table().Check(*this); }
};

}  // namespace povbench
