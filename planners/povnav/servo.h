#pragma once

#include "planners/api/observation.h"

namespace povbench::povnav {

// Stage 7: the visual-servo controller (paper section 3.3, after Chaumette
// and Hutchinson). The error is e = [lambda - lambda_0, phi - 0].
//   v     = v_cap * clamp((lambda - lambda_stop) / (lambda_0 - lambda_stop))
//                 * clamp(1 - |phi| / phi_stop)     (the last: phi_stop > 0)
//   v_cap = min(v_max, goal_speed_gain * goal distance)  (gain > 0)
//   omega = clamp((k_p phi + k_d dphi/dt) / L, -omega_max, omega_max)
// Full speed beyond lambda_0, a stop at lambda_stop, slower while the path
// bends hard. L = |dphi/dyaw| is the feature's interaction (image
// Jacobian) term: how fast phi moves when the robot turns, from the
// calibration at the look-ahead point (a pixel angle in the planning frame
// moves faster than the true bearing, by fx / p_x near the bottom), so
// that phi decays at the rate k_p whatever the look-ahead row; without it
// the loop gain varies several-fold and the robot oscillates when turning
// in place. dphi/dt is a true derivative over the measured dt, low-pass
// filtered with time constant tau (a pure difference would kick at every
// HOG switch); it restarts from zero after Reset(). An arc tighter than
// min_turn_radius is replaced by a turn in place (v = 0).
struct ServoGains {
  double lambda0 = 220.0;     // px
  double lambda_stop = 50.0;  // px
  double phi_stop = 1.5;      // rad
  double k_p = 1.5;           // 1/s
  double k_d = 0.2;           // dimensionless (rad/s per rad/s)
  double tau = 0.2;           // s
  double v_max = 1.0;
  double omega_max = 1.5;
  double min_turn_radius = 0.0;  // m; tighter arcs turn in place.
  // v is at most this times the distance to the goal (the authors' speed
  // profile); 0: off. phi_stop 0 leaves v independent of phi.
  double goal_speed_gain = 0.0;  // 1/s
};

class VisualServo {
 public:
  // Throws std::invalid_argument unless lambda0 > lambda_stop: the speed
  // ramps between them.
  explicit VisualServo(const ServoGains& gains);

  // `phi_per_yaw` is L (> 0); 1 uses the gains as they are.
  // `goal_distance` (m) caps v through goal_speed_gain.
  Action Step(double lambda, double phi, double dt, double phi_per_yaw = 1.0,
              double goal_distance = 0.0);
  void Reset() { has_previous_ = false; }
  double derivative() const { return derivative_; }
  const ServoGains& gains() const { return gains_; }

 private:
  ServoGains gains_;
  bool has_previous_ = false;
  double previous_phi_ = 0.0;
  double derivative_ = 0.0;
};

}  // namespace povbench::povnav
