#include "planners/motion/arc.h"

#include <cmath>

namespace povbench::motion {

FootprintPose ArcPose(double v, double omega, double t) {
  if (std::abs(omega) < 1e-9) {
    return {v * t, 0.0, 0.0};
  }
  const double yaw = omega * t;
  const double r = v / omega;
  return {r * std::sin(yaw), r * (1.0 - std::cos(yaw)), yaw};
}

ArcTurn TurnAt(double omega, double t) {
  const double yaw = omega * t;
  return {omega, yaw, std::sin(yaw), std::cos(yaw)};
}

FootprintPose ArcPose(double v, const ArcTurn& turn, double t) {
  if (std::abs(turn.omega) < 1e-9) {
    return {v * t, 0.0, 0.0, 1.0, 0.0};  // cos 0 and sin 0, exactly.
  }
  const double r = v / turn.omega;
  return {r * turn.sin_yaw, r * (1.0 - turn.cos_yaw), turn.yaw, turn.cos_yaw,
          turn.sin_yaw};
}

}  // namespace povbench::motion

namespace povbench::motion {

bool StopsInTime(double v, double omega, double free_time, double dt,
                 double a_max, double alpha_max) {
  if (free_time <= 0.0) {
    return false;
  }
  const double v_abs = std::abs(v);
  const double w_abs = std::abs(omega);
  return v_abs * dt + v_abs * v_abs / (2.0 * a_max) <= v_abs * free_time &&
         w_abs * dt + w_abs * w_abs / (2.0 * alpha_max) <= w_abs * free_time;
}

}  // namespace povbench::motion
