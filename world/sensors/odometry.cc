#include "world/sensors/odometry.h"

#include <cmath>

#include "world/geometry/geometry.h"

namespace povbench {

Odometry::Odometry(const OdometrySpec& spec, const Pose2& start,
                   const Eigen::Vector2d& goal, Rng* rng)
    : spec_(spec),
      rng_(rng),
      last_truth_(start),
      believed_(start),
      goal_(goal) {
  if (spec_.goal_offset_sigma > 0.0) {
    goal_ += spec_.goal_offset_sigma *
             Eigen::Vector2d(rng_->Normal(), rng_->Normal());
  }
}

void Odometry::Update(const Pose2& truth) {
  if (spec_.exact()) {
    believed_ = truth;
    last_truth_ = truth;
    return;
  }
  // The motion since the last step in the previous body frame, applied to
  // the believed pose with noise whose variance grows with the motion.
  const Eigen::Vector2d step = last_truth_.Inverse(truth.xy());
  const double turn = WrapAngle(truth.yaw - last_truth_.yaw);
  const double distance = step.norm();
  Eigen::Vector2d noisy = step;
  double noisy_turn = turn;
  if (distance > 0.0 && spec_.drift_per_metre > 0.0) {
    const double sigma = spec_.drift_per_metre * std::sqrt(distance);
    noisy += sigma * Eigen::Vector2d(rng_->Normal(), rng_->Normal());
  }
  const double yaw_sigma =
      spec_.yaw_drift_per_radian * std::sqrt(std::abs(turn)) +
      spec_.yaw_drift_per_metre * std::sqrt(distance);
  if (yaw_sigma > 0.0) {
    noisy_turn += yaw_sigma * rng_->Normal();
  }
  const Eigen::Vector2d moved = believed_.Apply(noisy);
  believed_ = {moved.x(), moved.y(), WrapAngle(believed_.yaw + noisy_turn)};
  last_truth_ = truth;
}

Eigen::Vector2d Odometry::GoalInBody() const {
  return believed_.Inverse(goal_);
}

}  // namespace povbench
