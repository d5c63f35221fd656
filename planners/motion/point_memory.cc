#include "planners/motion/point_memory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "planners/motion/arc.h"

namespace povbench::motion {

using Eigen::Vector2d;

Vector2d CarryPoint(const Vector2d& p, double v, double omega, double dt) {
  // The body drove the unicycle arc (v, omega) for dt: the point's
  // coordinates relative to the arc's end pose.
  const FootprintPose end = ArcPose(v, omega, dt);
  const Vector2d d = p - Vector2d(end.x, end.y);
  return {std::cos(end.yaw) * d.x() + std::sin(end.yaw) * d.y(),
          -std::sin(end.yaw) * d.x() + std::cos(end.yaw) * d.y()};
}

void PointMemory::Update(double v, double omega, double dt,
                         const std::vector<Vector2d>& seen,
                         const CameraModel& camera) {
  std::vector<Remembered> kept;
  kept.reserve(points_.size() + seen.size());
  for (const Remembered& r : points_) {
    Remembered next{CarryPoint(r.p, v, omega, dt), r.age + dt};
    if (next.age > lifetime_ || next.p.norm() > range_) {
      continue;
    }
    // Ground the camera now sees is described by this frame alone.
    const auto pixel = camera.ProjectGround(next.p);
    if (pixel && pixel->x() >= 0.0 && pixel->x() < camera.width() &&
        pixel->y() >= 0.0 && pixel->y() < camera.height()) {
      continue;
    }
    kept.push_back(next);
  }
  for (const Vector2d& p : seen) {
    if (p.norm() <= range_) {
      kept.push_back({p, 0.0});
    }
  }
  // One point per kCell square (2 cm: the margins are a few cm) is enough for a
  // clearance test and keeps the memory from growing with the image width:
  // adjacent columns of a near obstacle are millimetres apart. The newest point
  // of a cell wins.
  std::unordered_set<int64_t> cells;
  points_.clear();
  for (auto it = kept.rbegin(); it != kept.rend(); ++it) {
    const int64_t cx = static_cast<int64_t>(std::floor(it->p.x() / kCell));
    const int64_t cy = static_cast<int64_t>(std::floor(it->p.y() / kCell));
    if (cells.insert((cx << 32) ^ (cy & 0xffffffff)).second) {
      points_.push_back(*it);
    }
  }
}

std::vector<Vector2d> PointMemory::OutOfView() const {
  std::vector<Vector2d> out;
  out.reserve(points_.size());
  for (const Remembered& r : points_) {
    if (r.age > 0.0) {
      out.push_back(r.p);
    }
  }
  return out;
}

}  // namespace povbench::motion
