#include "planners/povnav/authors/authors_config.h"

namespace povbench {

namespace {

using povnav::authors::MarchUnit;
using povnav::authors::PhiUnit;
using C = AuthorsConfig;

// The HOG's and the path's parameters.
ConfigTable<C> GeometryTable() {
  return ConfigTable<C>()
      .Number("authors_w1", &C::authors_w1, 0.0, 1000.0,
              "authors' HOG: weight of f1, the angle (rad) between the "
              "pixel and the POG seen from the bottom centre")
      .Number("authors_w2", &C::authors_w2, 0.0, 1000.0,
              "authors' HOG: weight of |pog_row - p_row| (px), added to "
              "w1 f1 unnormalised")
      .Integer("authors_half_width_px", &C::authors_half_width_px, 0, 1000,
               "authors' HOG: px to the left and right of a candidate "
               "pixel that must be navigable (the fixed footprint)")
      .Integer("authors_step_px", &C::authors_step_px, 1, 1000,
               "authors' path: px between the rows of its nodes")
      .Integer("authors_m", &C::authors_m, 0, 100,
               "authors' path: a node at x needs x +- m * (rows marched) "
               "navigable")
      .Choice("authors_march_unit", &C::authors_march_unit,
              {{"rows", MarchUnit::kRows}, {"steps", MarchUnit::kSteps}},
              "authors' path: what `rows marched` counts: pixel rows from "
              "the HOG (rows) or the steps taken (steps)");
}

// The servo's parameters, appended to `table`.
ConfigTable<C>& ServoFields(ConfigTable<C>& table) {
  return table
      .Number("authors_kp_goal", &C::authors_kp_goal, 0.0, 100.0,
              "authors' servo: v_goal per m of goal distance")
      .Number("authors_kd_goal", &C::authors_kd_goal, 0.0, 100.0,
              "authors' servo: v_goal per m/s of the filtered derivative")
      .Number("authors_kp_prox", &C::authors_kp_prox, 0.0, 10.0,
              "authors' servo: v_prox (m/s) per px of lambda - lambda0")
      .Number("authors_kd_prox", &C::authors_kd_prox, 0.0, 10.0,
              "authors' servo: v_prox per px/s of the filtered derivative")
      .Number("authors_lambda0_px", &C::authors_lambda0_px, 0.0, 10000.0,
              "authors' servo: px of proximity lambda at which v_prox is 0")
      .Number("authors_prox_band_px", &C::authors_prox_band_px, -10000.0,
              10000.0,
              "authors' servo: v = v_prox while lambda - lambda0 is below "
              "this (px), else v_goal")
      .Number("authors_kp_phi", &C::authors_kp_phi, 0.0, 100.0,
              "authors' servo: omega (rad/s) per unit of phi")
      .Number("authors_kd_phi", &C::authors_kd_phi, 0.0, 100.0,
              "authors' servo: omega per unit/s of the filtered dphi/dt")
      .Choice("authors_phi_unit", &C::authors_phi_unit,
              {{"rad", PhiUnit::kRad}, {"deg", PhiUnit::kDeg}},
              "authors' servo: the unit phi enters the omega loop in")
      .Number("authors_lowpass", &C::authors_lowpass, 0.0, 1.0,
              "authors' servo: d_f <- a d_f + (1 - a) d_raw in every loop")
      .Number("authors_v_max", &C::authors_v_max, 0.0, 10.0,
              "authors' servo: m/s cap on |v| (and the robot's v_max)")
      .Number("authors_omega_max", &C::authors_omega_max, 0.0, 20.0,
              "authors' servo: rad/s cap on |omega| (and the robot's)")
      .Number("authors_goal_stop", &C::authors_goal_stop, 0.0, 50.0,
              "authors': m from the goal within which it outputs (0, 0)");
}

}  // namespace

const ConfigTable<AuthorsConfig>& AuthorsConfig::Table() {
  static const ConfigTable<C> table = [] {
    ConfigTable<C> t = GeometryTable();
    ServoFields(t);
    return t;
  }();
  return table;
}

}  // namespace povbench
