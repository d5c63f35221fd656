#include "planners/povnav/servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace povbench::povnav {

VisualServo::VisualServo(const ServoGains& gains) : gains_(gains) {
  if (!(gains.lambda0 > gains.lambda_stop)) {
    throw std::invalid_argument(
        "the servo's lambda0 must exceed its lambda_stop");
  }
}

Action VisualServo::Step(double lambda, double phi, double dt,
                         double phi_per_yaw, double goal_distance) {
  const ServoGains& g = gains_;
  if (has_previous_ && dt > 0.0) {
    const double raw = (phi - previous_phi_) / dt;
    const double blend = dt / (g.tau + dt);
    derivative_ += blend * (raw - derivative_);
  } else {
    derivative_ = 0.0;
  }
  previous_phi_ = phi;
  has_previous_ = true;

  const double span = g.lambda0 - g.lambda_stop;  // > 0 (VisualServo).
  const double proximity =
      std::clamp((lambda - g.lambda_stop) / span, 0.0, 1.0);
  const double alignment =
      g.phi_stop > 0.0 ? std::clamp(1.0 - std::abs(phi) / g.phi_stop, 0.0, 1.0)
                       : 1.0;
  const double v_cap =
      g.goal_speed_gain > 0.0
          ? std::min(g.v_max, g.goal_speed_gain * goal_distance)
          : g.v_max;
  Action a;
  a.v = v_cap * proximity * alignment;
  const double jacobian = std::max(phi_per_yaw, 1e-3);
  a.omega = std::clamp((g.k_p * phi + g.k_d * derivative_) / jacobian,
                       -g.omega_max, g.omega_max);
  // Arcs tighter than min_turn_radius become turns in place: a tight arc
  // swings the footprint's front corner sideways into the blind zone
  // between the bumper and the image's bottom row, where the camera sees
  // nothing; a turn in place sweeps only the footprint's own circle.
  if (g.min_turn_radius > 0.0 && std::abs(a.omega) * g.min_turn_radius > a.v) {
    a.v = 0.0;
  }
  return a;
}

}  // namespace povbench::povnav
