#pragma once

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace povbench::circle_math {

// Angles and points on circles, shared by the shortest path's graph
// (shortest_path.cc) and its search (shortest_path_search.cc).

inline double AngleOf(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x());
}

inline Eigen::Vector2d OnCircle(const Eigen::Vector2d& c, double r,
                                double angle) {
  return c + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// Counter-clockwise sweep from `from` to `to`, in [0, 2 pi).
inline double CcwSweep(double from, double to) {
  double d = std::fmod(to - from, 2.0 * std::numbers::pi);
  if (d < 0.0) {
    d += 2.0 * std::numbers::pi;
  }
  return d;
}

}  // namespace povbench::circle_math
