#include "planners/povnav/safety_governor.h"

#include <algorithm>
#include <cmath>

#include "planners/motion/arc.h"

namespace povbench::povnav {

std::vector<Eigen::Vector2d> HorizonGroundPoints(const std::vector<int>& psi,
                                                 const CameraModel& camera,
                                                 double max_range) {
  std::vector<Eigen::Vector2d> points;
  const int h = camera.height();
  for (int u = 0; u < static_cast<int>(psi.size()); ++u) {
    if (psi[u] <= 0) {
      continue;  // Navigable to the top: nothing seen in this column.
    }
    const auto ground = camera.GroundPoint(u + 0.5, std::min(psi[u], h));
    if (ground && ground->norm() <= max_range) {
      points.push_back(*ground);
    }
  }
  return points;
}

namespace {
// The speed, as a fraction of v_max, of the governor's last resort.
constexpr double kCreepFraction = 0.25;
}  // namespace

GovernedAction GovernCommand(const Action& desired,
                             const motion::ObstacleField& obstacles,
                             const RobotSpec& robot, double control_dt,
                             const GovernorConfig& config) {
  const double hx = 0.5 * robot.footprint.x() + config.margin;
  const double hy = 0.5 * robot.footprint.y() + config.margin;
  const int steps = std::max(
      1, static_cast<int>(std::lround(config.horizon / config.sim_dt)));
  std::vector<motion::FootprintPose> poses(steps);
  const auto safe = [&](const Action& a) {
    for (int k = 0; k < steps; ++k) {
      poses[k] = motion::ArcPose(a.v, a.omega, (k + 1) * config.sim_dt);
    }
    // Only contact matters here, so the clearance cap can be small.
    const int contact = obstacles.ClearanceAlong(poses, hx, hy, 0.05).contact;
    return contact < 0 ||
           motion::StopsInTime(a.v, a.omega, contact * config.sim_dt,
                               control_dt, robot.a_max, robot.alpha_max);
  };
  for (double scale : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const Action a{desired.v * scale, desired.omega};
    if (safe(a)) {
      return {a, scale, false};
    }
  }
  // Even turning in place touches: the footprint's corner swings into an
  // obstacle beside the robot (a tree it is rounding, remembered out of
  // view). Creeping straight on carries the body past it before it turns.
  const Action creep{kCreepFraction * robot.v_max, 0.0};
  if (desired.v >= 0.0 && safe(creep)) {
    return {creep, desired.v > 0.0 ? creep.v / desired.v : 0.0, false};
  }
  // Wedged (the obstacle beside, another ahead of the corner): turning the
  // other way swings the corner off the obstacle until creeping is free.
  if (desired.omega != 0.0) {
    const Action away{0.0, -desired.omega};
    if (safe(away)) {
      return {away, 0.0, false};
    }
  }
  return {{0.0, 0.0}, 0.0, true};
}

}  // namespace povbench::povnav
