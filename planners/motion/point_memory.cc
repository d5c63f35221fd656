#include "planners/motion/point_memory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "planners/motion/arc.h"

namespace povbench::motion {

using Eigen::Vector2d;

namespace {

constexpr double kEdge = 0.5;  // px

// A point's coordinates in the frame of `end` (a pose in the old frame).
Vector2d InFrameOf(const FootprintPose& end, const Vector2d& p) {
  const double c = std::cos(end.yaw), s = std::sin(end.yaw);
  const Vector2d d = p - Vector2d(end.x, end.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

}  // namespace

Vector2d CarryPoint(const Vector2d& p, double v, double omega, double dt) {
  // The body drove the unicycle arc (v, omega) for dt: the point's
  // coordinates relative to the arc's end pose.
  return InFrameOf(ArcPose(v, omega, dt), p);
}

void PointMemory::Update(double v, double omega, double dt,
                         const std::vector<Vector2d>& seen,
                         const CameraModel& camera) {
  // Last tick's points, carried; newest first, so that thinning keeps the
  // newest point of a cell.
  std::vector<Remembered> carried;
  carried.reserve(points_.size());
  // The same motion for every point: the arc's end pose once.
  const FootprintPose end = ArcPose(v, omega, dt);
  for (auto it = points_.rbegin(); it != points_.rend(); ++it) {
    Remembered next{InFrameOf(end, it->p), it->age + dt};
    if (next.age > lifetime_ || next.p.norm() > range_) {
      continue;
    }
    // Ground the camera now sees is described by this frame alone. The
    // image's edges count as in view (half a pixel beyond them), or the
    // horizon's points on the bottom edge would be remembered every tick.
    const auto pixel = camera.ProjectGround(next.p);
    if (pixel && pixel->x() >= -kEdge && pixel->x() <= camera.width() + kEdge &&
        pixel->y() >= -kEdge && pixel->y() <= camera.height() + kEdge) {
      continue;
    }
    carried.push_back(next);
  }
  // One remembered point per kCell square (2 cm: the margins are a few cm)
  // is enough for a clearance test and keeps the memory from growing with
  // the image width: adjacent columns of a near obstacle are millimetres
  // apart. Only points that left the view are thinned; this frame's points
  // mostly stay in view and are dropped next tick, so thinning them too
  // would be wasted work.
  cells_.clear();
  points_.clear();
  for (const Remembered& r : carried) {
    const int64_t cx = static_cast<int64_t>(std::floor(r.p.x() / kCell));
    const int64_t cy = static_cast<int64_t>(std::floor(r.p.y() / kCell));
    if (cells_.insert((cx << 32) ^ (cy & 0xffffffff)).second) {
      points_.push_back(r);
    }
  }
  std::reverse(points_.begin(), points_.end());  // Oldest first again.
  for (const Vector2d& p : seen) {
    if (p.norm() <= range_) {
      points_.push_back({p, 0.0});
    }
  }
}

void PointMemory::AppendOutOfView(std::vector<Vector2d>* points) const {
  for (const Remembered& r : points_) {
    if (r.age > 0.0) {
      points->push_back(r.p);
    }
  }
}

std::vector<Vector2d> PointMemory::OutOfView() const {
  std::vector<Vector2d> out;
  AppendOutOfView(&out);
  return out;
}

}  // namespace povbench::motion
