#include "world/geometry/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace povbench {

using Eigen::Vector2d;

double Cross(const Vector2d& a, const Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double SignedArea(const Polygon& polygon) {
  double twice = 0.0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    twice += Cross(polygon[i], polygon[(i + 1) % n]);
  }
  return 0.5 * twice;
}

Polygon CounterClockwise(Polygon polygon) {
  if (SignedArea(polygon) < 0.0) {
    std::reverse(polygon.begin(), polygon.end());
  }
  return polygon;
}

namespace {

// Orientation of c relative to the directed line a->b: +1 left, -1 right,
// 0 collinear (within a tolerance scaled to the coordinates).
int Orientation(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const double value = Cross(b - a, c - a);
  const double scale = (b - a).norm() * (c - a).norm();
  if (std::abs(value) <= 1e-12 * std::max(scale, 1e-300)) {
    return 0;
  }
  return value > 0.0 ? 1 : -1;
}

bool OnSegment(const Vector2d& a, const Vector2d& b, const Vector2d& p) {
  return std::min(a.x(), b.x()) - 1e-12 <= p.x() &&
         p.x() <= std::max(a.x(), b.x()) + 1e-12 &&
         std::min(a.y(), b.y()) - 1e-12 <= p.y() &&
         p.y() <= std::max(a.y(), b.y()) + 1e-12;
}

}  // namespace

bool SegmentsIntersect(const Vector2d& a, const Vector2d& b, const Vector2d& c,
                       const Vector2d& d) {
  const int o1 = Orientation(a, b, c);
  const int o2 = Orientation(a, b, d);
  const int o3 = Orientation(c, d, a);
  const int o4 = Orientation(c, d, b);
  if (o1 != o2 && o3 != o4) {
    return true;
  }
  return (o1 == 0 && OnSegment(a, b, c)) || (o2 == 0 && OnSegment(a, b, d)) ||
         (o3 == 0 && OnSegment(c, d, a)) || (o4 == 0 && OnSegment(c, d, b));
}

bool IsSimplePolygon(const Polygon& polygon) {
  const size_t n = polygon.size();
  if (n < 3 || std::abs(SignedArea(polygon)) <= 1e-12) {
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    const Vector2d& a = polygon[i];
    const Vector2d& b = polygon[(i + 1) % n];
    if ((b - a).norm() <= 1e-12) {
      return false;  // Repeated vertex.
    }
    for (size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      const Vector2d& c = polygon[j];
      const Vector2d& d = polygon[(j + 1) % n];
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back on
        // each other (collinear and overlapping).
        const Vector2d& shared = (j == i + 1) ? b : a;
        const Vector2d& far_i = (j == i + 1) ? a : b;
        const Vector2d& far_j = (j == i + 1) ? d : c;
        if (Orientation(far_i, shared, far_j) == 0 &&
            (far_i - shared).dot(far_j - shared) > 0.0) {
          return false;
        }
        continue;
      }
      if (SegmentsIntersect(a, b, c, d)) {
        return false;
      }
    }
  }
  return true;
}

bool IsConvex(const Polygon& polygon) {
  const size_t n = polygon.size();
  int sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const int o =
        Orientation(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]);
    if (o == 0) {
      continue;
    }
    if (sign == 0) {
      sign = o;
    } else if (o != sign) {
      return false;
    }
  }
  return true;
}

bool PointInPolygon(const Vector2d& p, const Polygon& polygon) {
  // Crossing number; points on the boundary may go either way.
  bool inside = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2d& a = polygon[i];
    const Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x =
          a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) {
        inside = !inside;
      }
    }
  }
  return inside;
}

double PointSegmentDistance(const Vector2d& p, const Vector2d& a,
                            const Vector2d& b) {
  const Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) {
    return (p - a).norm();
  }
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double SegmentSegmentDistance(const Vector2d& a, const Vector2d& b,
                              const Vector2d& c, const Vector2d& d) {
  if (SegmentsIntersect(a, b, c, d)) {
    return 0.0;
  }
  return std::min({PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d),
                   PointSegmentDistance(c, a, b),
                   PointSegmentDistance(d, a, b)});
}

double PointPolygonDistance(const Vector2d& p, const Polygon& polygon) {
  if (PointInPolygon(p, polygon)) {
    return 0.0;
  }
  double best = INFINITY;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    best = std::min(best,
                    PointSegmentDistance(p, polygon[i], polygon[(i + 1) % n]));
  }
  return best;
}

double SegmentPolygonDistance(const Vector2d& a, const Vector2d& b,
                              const Polygon& polygon) {
  if (PointInPolygon(a, polygon) || PointInPolygon(b, polygon)) {
    return 0.0;
  }
  double best = INFINITY;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    best = std::min(
        best, SegmentSegmentDistance(a, b, polygon[i], polygon[(i + 1) % n]));
    if (best == 0.0) {
      break;
    }
  }
  return best;
}

Polygon BoxCorners(const Vector2d& center, const Vector2d& size, double yaw) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double hx = 0.5 * size.x();
  const double hy = 0.5 * size.y();
  Polygon corners;
  for (const auto& [sx, sy] : {std::pair{-1.0, -1.0}, std::pair{1.0, -1.0},
                               std::pair{1.0, 1.0}, std::pair{-1.0, 1.0}}) {
    const double x = sx * hx;
    const double y = sy * hy;
    corners.emplace_back(center.x() + c * x - s * y,
                         center.y() + s * x + c * y);
  }
  return corners;
}

std::vector<Polygon> Triangulate(const Polygon& input) {
  Polygon polygon = CounterClockwise(input);
  std::vector<Polygon> triangles;
  std::vector<size_t> index(polygon.size());
  for (size_t i = 0; i < index.size(); ++i) {
    index[i] = i;
  }
  // Ear clipping: O(n^3) worst case, fine for hand-written obstacles.
  size_t guard = 0;
  while (index.size() > 3 && guard < 10000) {
    ++guard;
    bool clipped = false;
    const size_t n = index.size();
    for (size_t k = 0; k < n; ++k) {
      const Vector2d& a = polygon[index[(k + n - 1) % n]];
      const Vector2d& b = polygon[index[k]];
      const Vector2d& c = polygon[index[(k + 1) % n]];
      if (Cross(b - a, c - b) <= 0.0) {
        continue;  // Reflex or flat: not an ear.
      }
      bool contains_other = false;
      for (size_t m = 0; m < n && !contains_other; ++m) {
        if (m == k || m == (k + 1) % n || m == (k + n - 1) % n) {
          continue;
        }
        const Vector2d& p = polygon[index[m]];
        contains_other = Cross(b - a, p - a) >= 0.0 &&
                         Cross(c - b, p - b) >= 0.0 &&
                         Cross(a - c, p - c) >= 0.0;
      }
      if (contains_other) {
        continue;
      }
      triangles.push_back({a, b, c});
      index.erase(index.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) {
      break;  // Degenerate remainder; callers validate simplicity first.
    }
  }
  if (index.size() == 3) {
    triangles.push_back(
        {polygon[index[0]], polygon[index[1]], polygon[index[2]]});
  }
  return triangles;
}

double WrapAngle(double angle) {
  const double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle + std::numbers::pi, two_pi);
  if (wrapped <= 0.0) {
    wrapped += two_pi;
  }
  return wrapped - std::numbers::pi;
}

}  // namespace povbench
