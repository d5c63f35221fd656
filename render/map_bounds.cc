#include "render/map_bounds.h"

#include <cmath>

#include "world/geometry/geometry.h"

namespace povbench {

namespace {

// The start's heading tick is this long (render/map_render.cc draws it).
constexpr double kHeadingTick = 0.8;  // m

}  // namespace

Eigen::AlignedBox2d DrawnBounds(const Scenario& s, const Eigen::Vector3d& start,
                                const Eigen::Vector2d& goal,
                                const std::vector<MapTrack>& tracks,
                                double margin) {
  Eigen::AlignedBox2d box(start.head<2>());
  box.extend(start.head<2>() +
             kHeadingTick *
                 Eigen::Vector2d(std::cos(start.z()), std::sin(start.z())));
  const Eigen::Vector2d tolerance =
      Eigen::Vector2d::Constant(s.episodes.goal_tolerance);
  box.extend(goal - tolerance).extend(goal + tolerance);
  for (const MapTrack& t : tracks) {
    for (const Eigen::Vector3d& p : t.poses) {
      box.extend(p.head<2>());
    }
    if (!t.poses.empty()) {
      const Eigen::Vector3d& e = t.poses.back();
      for (const Eigen::Vector2d& c :
           BoxCorners(e.head<2>(), s.robot.footprint, e.z())) {
        box.extend(c);
      }
    }
  }
  box.min() -= Eigen::Vector2d::Constant(margin);
  box.max() += Eigen::Vector2d::Constant(margin);
  const Eigen::AlignedBox2d arena(Eigen::Vector2d::Zero(), s.arena_size);
  return box.intersects(arena) ? box.intersection(arena) : box;
}

}  // namespace povbench
