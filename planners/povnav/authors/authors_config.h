#pragma once

#include "planners/api/config_table.h"
#include "planners/povnav/authors/authors_path.h"
#include "planners/povnav/authors/authors_servo.h"

namespace povbench {

// The parameters of `povnav-authors` (AuthorsPovNavPlanner), the algorithm
// of the POVNav authors' public code; the defaults are that code's
// runtime configuration's (README.md in this folder). Every name starts
// with `authors_` so that the table can be included into PovNavConfig's.
struct AuthorsConfig {
  // The HOG: w1 f1 (rad) + w2 |pog_row - p_row| (px), unnormalised.
  double authors_w1 = 1.0;
  double authors_w2 = 100.0;
  int authors_half_width_px = 10;
  // The path.
  int authors_step_px = 5;
  int authors_m = 4;
  povnav::authors::MarchUnit authors_march_unit =
      povnav::authors::MarchUnit::kRows;
  // The three PD loops.
  double authors_kp_goal = 0.4;  // 1/s
  double authors_kd_goal = 0.7;
  double authors_kp_prox = 0.015;  // m/s per px
  double authors_kd_prox = 0.0011;
  double authors_lambda0_px = 50.0;
  double authors_prox_band_px = 20.0;
  double authors_kp_phi = 0.07;
  double authors_kd_phi = 0.02;
  povnav::authors::PhiUnit authors_phi_unit = povnav::authors::PhiUnit::kRad;
  double authors_lowpass = 0.8;
  // Limits and the stop.
  double authors_v_max = 0.5;       // m/s
  double authors_omega_max = 3.14;  // rad/s
  double authors_goal_stop = 0.5;   // m

  static const ConfigTable<AuthorsConfig>& Table();
  // Throws ParamError naming the first field out of its range.
  void Validate() const { Table().Check(*this); }
};

}  // namespace povbench
