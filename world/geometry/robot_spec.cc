#include "world/geometry/robot_spec.h"

#include <algorithm>

namespace povbench {

double RobotSpec::InscribedRadius() const {
  return 0.5 * std::min(footprint.x(), footprint.y());
}

double RobotSpec::CircumscribedRadius() const {
  return 0.5 * footprint.norm();
}

}  // namespace povbench
