#include "planners/povnav/authors/authors_servo.h"

#include <algorithm>
#include <numbers>

#include "planners/vision/horizon.h"

namespace povbench::povnav::authors {

double PdLoop::Step(double error, double dt) {
  const double raw = has_previous_ && dt > 0.0 ? (error - previous_) / dt : 0.0;
  derivative_ = lowpass_ * derivative_ + (1.0 - lowpass_) * raw;
  previous_ = error;
  has_previous_ = true;
  return kp_ * error + kd_ * derivative_;
}

void PdLoop::Reset() {
  has_previous_ = false;
  previous_ = 0.0;
  derivative_ = 0.0;
}

int BottomRunProximity(const cv::Mat& mask, std::vector<int>* psi) {
  VisualHorizon(mask, psi);
  int lambda = mask.rows;
  for (const int top : *psi) {
    lambda = std::min(lambda, mask.rows - top);
  }
  return lambda;
}

AuthorsServo::AuthorsServo(const AuthorsServoGains& gains)
    : gains_(gains),
      goal_(gains.kp_goal, gains.kd_goal, gains.lowpass),
      prox_(gains.kp_prox, gains.kd_prox, gains.lowpass),
      phi_(gains.kp_phi, gains.kd_phi, gains.lowpass) {}

Action AuthorsServo::Step(double goal_distance, double lambda,
                          const std::optional<double>& phi, double dt) {
  const AuthorsServoGains& g = gains_;
  const double e = lambda - g.lambda0;
  const double v_goal = goal_.Step(goal_distance, dt);
  const double v_prox = prox_.Step(e, dt);
  double omega = 0.0;
  if (phi) {
    const double scale =
        g.phi_unit == PhiUnit::kDeg ? 180.0 / std::numbers::pi : 1.0;
    omega = phi_.Step(*phi * scale, dt);
  } else {
    phi_.Reset();
  }
  Action a;
  a.v = std::clamp(e < g.prox_band ? v_prox : v_goal, -g.v_max, g.v_max);
  a.omega = std::clamp(omega, -g.omega_max, g.omega_max);
  return a;
}

void AuthorsServo::Reset() {
  goal_.Reset();
  prox_.Reset();
  phi_.Reset();
}

}  // namespace povbench::povnav::authors
