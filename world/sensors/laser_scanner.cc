#include "world/sensors/laser_scanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <box2d/box2d.h>

namespace povbench {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr float kNoReturn = std::numeric_limits<float>::infinity();

// The fixtures the laser can see within the query box: not the robot, and
// taller than the mount.
class VisibleFixtures : public b2QueryCallback {
 public:
  VisibleFixtures(const World& world, double mount_height)
      : world_(world), mount_height_(mount_height) {}
  bool ReportFixture(b2Fixture* fixture) override {
    const BodyTag& tag = world_.TagOf(fixture);
    if (!tag.is_robot && tag.height > mount_height_) {
      found.push_back(fixture);
    }
    return true;
  }
  std::vector<const b2Fixture*> found;

 private:
  const World& world_;
  double mount_height_;
};

}  // namespace

LaserScanner::LaserScanner(const LaserSpec& spec) : spec_(spec) {
  cos_.resize(spec_.beams);
  sin_.resize(spec_.beams);
  for (int k = 0; k < spec_.beams; ++k) {
    cos_[k] = std::cos(spec_.angle(k));
    sin_[k] = std::sin(spec_.angle(k));
  }
  ranges_.resize(spec_.beams);
}

template <typename F>
void LaserScanner::ForBeamsBetween(double lo, double hi, F&& f) {
  const double a0 = spec_.angle_min();
  const double inc = spec_.angle_increment();
  const int last = spec_.beams - 1;
  for (const double shift : {-kTwoPi, 0.0, kTwoPi}) {
    int k_lo = 0;
    int k_hi = last;
    if (inc > 0.0) {
      k_lo = static_cast<int>(std::ceil((lo + shift - a0) / inc));
      k_hi = static_cast<int>(std::floor((hi + shift - a0) / inc));
    } else if (lo + shift > a0 || hi + shift < a0) {
      continue;
    }
    k_lo = std::max(k_lo, 0);
    k_hi = std::min(k_hi, last);
    for (int k = k_lo; k <= k_hi; ++k) {
      f(k);
    }
  }
}

void LaserScanner::HitCircle(double cx, double cy, double r) {
  const double d2 = cx * cx + cy * cy;
  if (d2 <= r * r) {
    return;  // The sensor inside an obstacle sees nothing in range.
  }
  const double centre = std::atan2(cy, cx);
  const double half = std::asin(r / std::sqrt(d2));
  ForBeamsBetween(centre - half, centre + half, [&](int k) {
    const double along = cos_[k] * cx + sin_[k] * cy;
    const double disc = r * r - (d2 - along * along);
    if (along > 0.0 && disc >= 0.0) {
      const float t = static_cast<float>(along - std::sqrt(disc));
      ranges_[k] = std::min(ranges_[k], t);
    }
  });
}

void LaserScanner::HitSegment(double ax, double ay, double bx, double by) {
  const double ta = std::atan2(ay, ax);
  const double span = std::remainder(std::atan2(by, bx) - ta, kTwoPi);
  const double ex = bx - ax;
  const double ey = by - ay;
  ForBeamsBetween(std::min(ta, ta + span), std::max(ta, ta + span), [&](int k) {
    // t dir = a + s e: Cramer's rule on the 2 x 2 system.
    const double denom = cos_[k] * ey - sin_[k] * ex;
    if (std::abs(denom) < 1e-12) {
      return;
    }
    const double t = (ax * ey - ay * ex) / denom;
    const double s = (ax * sin_[k] - ay * cos_[k]) / denom;
    if (t > 0.0 && s >= -1e-9 && s <= 1.0 + 1e-9) {
      ranges_[k] = std::min(ranges_[k], static_cast<float>(t));
    }
  });
}

void LaserScanner::Scan(const World& world, Rng* rng, LaserScan* scan) {
  const Pose2 pose = world.robot_pose();
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const double ox = pose.x + c * spec_.mount_forward;
  const double oy = pose.y + s * spec_.mount_forward;
  // A world point in the sensor frame.
  auto local = [&](const b2Vec2& p) {
    const double dx = p.x - ox;
    const double dy = p.y - oy;
    return b2Vec2(static_cast<float>(c * dx + s * dy),
                  static_cast<float>(-s * dx + c * dy));
  };
  const double reach = spec_.range_max;
  b2AABB box;
  box.lowerBound.Set(static_cast<float>(ox - reach),
                     static_cast<float>(oy - reach));
  box.upperBound.Set(static_cast<float>(ox + reach),
                     static_cast<float>(oy + reach));
  VisibleFixtures visible(world, spec_.mount_height);
  world.box2d().QueryAABB(&visible, box);
  std::fill(ranges_.begin(), ranges_.end(), kNoReturn);
  for (const b2Fixture* f : visible.found) {
    const b2Transform& xf = f->GetBody()->GetTransform();
    if (f->GetType() == b2Shape::e_circle) {
      const auto* circle = static_cast<const b2CircleShape*>(f->GetShape());
      const b2Vec2 p = local(b2Mul(xf, circle->m_p));
      HitCircle(p.x, p.y, circle->m_radius);
    } else if (f->GetType() == b2Shape::e_polygon) {
      const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
      for (int i = 0; i < poly->m_count; ++i) {
        const b2Vec2 a = local(b2Mul(xf, poly->m_vertices[i]));
        const b2Vec2 b =
            local(b2Mul(xf, poly->m_vertices[(i + 1) % poly->m_count]));
        HitSegment(a.x, a.y, b.x, b.y);
      }
    }
  }
  scan->spec = spec_;
  scan->ranges.resize(spec_.beams);
  const bool noisy = spec_.range_noise > 0.0 || spec_.dropout > 0.0;
  for (int k = 0; k < spec_.beams; ++k) {
    float r = ranges_[k];
    if (noisy) {
      if (spec_.range_noise > 0.0) {
        r += static_cast<float>(spec_.range_noise * rng->Normal());
      }
      if (spec_.dropout > 0.0 && rng->Bernoulli(spec_.dropout)) {
        r = std::numeric_limits<float>::quiet_NaN();
      }
    }
    if (!(r >= spec_.range_min && r <= spec_.range_max) && !std::isnan(r)) {
      r = kNoReturn;
    }
    scan->ranges[k] = r;
  }
}

}  // namespace povbench
