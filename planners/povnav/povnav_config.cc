#include "planners/povnav/povnav_config.h"

namespace povbench {

const ConfigTable<PovNavConfig>& PovNavConfig::Table() {
  using C = PovNavConfig;
  static const ConfigTable<C> table =
      ConfigTable<C>()
          .Choice("variant", &C::variant,
                  {{"full", PovNavVariant::kFull},
                   {"reachable_member", PovNavVariant::kReachableMember},
                   {"no_pareto", PovNavVariant::kNoPareto},
                   {"pog", PovNavVariant::kPog},
                   {"hog_direct", PovNavVariant::kHogDirect},
                   {"authors", PovNavVariant::kAuthors}},
                  "full: the paper (eq. 5's HOG, the path toward it); "
                  "reachable_member: the best Pareto member a safe path "
                  "reaches; no_pareto: HOG over all of I^N; pog: steer at "
                  "the POG; hog_direct: steer at the HOG without the path; "
                  "authors: the authors' public code's algorithm (its "
                  "authors_* parameters)")
          .Number("w1", &C::w1, 0.0, 100.0,
                  "HOG weight of the deviation f1 / pi")
          .Number("w2", &C::w2, 0.0, 100.0,
                  "HOG weight of the distance to the POG / diagonal")
          .Number("footprint_margin", &C::footprint_margin, 0.0, 2.0,
                  "m added to each side of the footprint width")
          .Include(&C::mask, MaskFilterConfig::Table())
          .Integer("max_shift", &C::max_shift, 1, 100,
                   "visual path: most columns it may shift per row")
          .Number("lookahead", &C::lookahead, 0.3, 50.0,
                  "m ahead (on the ground) of the path point that "
                  "gives phi")
          .Number("lambda0", &C::lambda0, 0.3, 50.0,
                  "m: safe proximity, full speed beyond (as pixels "
                  "through the calibration)")
          .Number("lambda_stop", &C::lambda_stop, 0.0, 50.0,
                  "m: proximity at which v reaches 0 (0: the image's "
                  "bottom edge; else the ground this far ahead must be in "
                  "view)")
          .Number("k_p", &C::k_p, 0.0, 50.0,
                  "rate (1/s) at which the servo closes phi")
          .Number("k_d", &C::k_d, 0.0, 10.0, "omega per rad/s of dphi/dt")
          .Number("tau", &C::tau, 0.0, 5.0,
                  "s: low-pass time constant of dphi/dt")
          .Number("max_speed", &C::max_speed, 0.05, 10.0,
                  "m/s: the highest linear speed (0.5: the authors' "
                  "code)")
          .Number("goal_speed_gain", &C::goal_speed_gain, 0.0, 10.0,
                  "1/s: v is at most this times the distance to the goal "
                  "(0.4: the authors' code; 0: off)")
          .Number("speed", &C::speed, 0.05, 1.0,
                  "fraction of the robot's v_max used")
          .Number("turn_rate", &C::turn_rate, 0.05, 1.0,
                  "fraction of omega_max when turning in place")
          .Number("w_persist", &C::w_persist, 0.0, 100.0,
                  "addition: HOG weight of the distance to where the last "
                  "HOG is now / diagonal (0: the paper's memoryless HOG)")
          .Number("min_subgoal", &C::min_subgoal, 0.0, 50.0,
                  "addition: m, the HOG must lie at least this far (as a "
                  "pixel distance through the calibration; 0: off)")
          .Boolean("feasible_pareto", &C::feasible_pareto,
                   "a reading: the decision space is the footprint-"
                   "feasible pixels only, so the Pareto set (or no_pareto's "
                   "argmin) is taken over pixels a safe path reaches "
                   "(false: the paper's Remark 1, the whole horizon)")
          .Boolean("servo_jacobian", &C::servo_jacobian,
                   "addition: divide omega by |dphi/dyaw| from the "
                   "calibration (false: the plain PD on phi)")
          .Number("phi_stop", &C::phi_stop, 0.0, 3.2,
                  "addition: rad, |phi| at which v reaches 0 (0: off, v "
                  "from lambda only)")
          .Number("min_turn_radius", &C::min_turn_radius, 0.0, 10.0,
                  "addition: m, arcs tighter than this become turns in "
                  "place (0: off)")
          .Number("behind_hysteresis", &C::behind_hysteresis, 0.0, 1.5,
                  "addition: rad beyond pi/2 the goal may fall while "
                  "following a path before the robot turns to it in place "
                  "(0: off)")
          .Boolean("blocked_turn", &C::blocked_turn,
                   "addition: with no column free, turn towards the goal "
                   "when it is out of view, else towards the freer image "
                   "half, and keep that side (false: towards the goal)")
          .Boolean("safety", &C::safety,
                   "addition: safety governor, cut v (down to a stop) when "
                   "the command's arc would hit the visible horizon")
          .Number("safety_horizon", &C::safety_horizon, 0.2, 10.0,
                  "addition: s the governor rolls each command out for")
          .Number("safety_memory", &C::safety_memory, 0.0, 60.0,
                  "addition: s the governor remembers horizon points that "
                  "left the view (0: only what is in view)")
          .Number("final_approach", &C::final_approach, 0.0, 50.0,
                  "addition: m, a goal in view nearer than this, with a "
                  "corridor of the footprint (with margin) to it on "
                  "visible navigable ground, is driven at directly (0: "
                  "off)")
          .Include(&C::authors, AuthorsConfig::Table())
          .Requires<double, double>(
              "lambda_stop", &C::lambda_stop, "lambda0", &C::lambda0,
              [](double stop, double full) { return stop < full; },
              "must lie nearer than");
  return table;
}

}  // namespace povbench
