#include "world/sensors/obstacle_fan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <box2d/box2d.h>

namespace povbench {

ObstacleFan::ObstacleFan(std::vector<double> azimuth,
                         std::vector<float> max_slope, double mount_forward,
                         double mount_height)
    : azimuth_(std::move(azimuth)),
      max_slope_(std::move(max_slope)),
      mount_forward_(mount_forward),
      camera_height_(static_cast<float>(mount_height)),
      bin_begin_(azimuth_.size() + 1),
      ray_begin_(azimuth_.size() + 1) {}

namespace {

// A fixture's bounding circle in the world frame at its body's current
// pose (obstacles are circles and convex polygons).
void BoundingCircle(const b2Fixture& fixture, double* x, double* y, double* r) {
  const b2Body& body = *fixture.GetBody();
  const b2Shape& shape = *fixture.GetShape();
  if (shape.GetType() == b2Shape::e_circle) {
    const auto& circle = static_cast<const b2CircleShape&>(shape);
    const b2Vec2 c = body.GetWorldPoint(circle.m_p);
    *x = c.x;
    *y = c.y;
    *r = circle.m_radius;
    return;
  }
  const auto& polygon = static_cast<const b2PolygonShape&>(shape);
  const b2Vec2 c = body.GetWorldPoint(polygon.m_centroid);
  double reach = 0.0;
  for (int i = 0; i < polygon.m_count; ++i) {
    const b2Vec2 p = body.GetWorldPoint(polygon.m_vertices[i]);
    reach = std::max(reach, std::hypot(double{p.x} - c.x, double{p.y} - c.y));
  }
  *x = c.x;
  *y = c.y;
  *r = reach + polygon.m_radius;
}

}  // namespace

void ObstacleFan::CollectCandidates(const World& world, double cx, double cy,
                                    double yaw) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const int n = rays();
  const double first = azimuth_.front();
  const double step = n > 1 ? azimuth_[1] - azimuth_[0] : 1.0;
  candidates_.clear();
  for (const b2Body* body = world.box2d().GetBodyList(); body != nullptr;
       body = body->GetNext()) {
    for (const b2Fixture* f = body->GetFixtureList(); f != nullptr;
         f = f->GetNext()) {
      const BodyTag& tag = world.TagOf(f);
      if (tag.is_robot) {
        continue;  // The camera does not see the robot itself.
      }
      double x, y, r;
      BoundingCircle(*f, &x, &y, &r);
      r = r * (1.0 + 1e-6) + 1e-4;  // Float shapes, double bounds.
      const double d = std::hypot(x - cx, y - cy);
      Candidate c{f, &tag, static_cast<float>(std::max(0.0, d - r)), 0, n - 1};
      if (d > r) {
        // The rays within the circle's angular half-width, two rays wider
        // either side; the fan is narrower than a half turn, so one of the
        // three turns of the bearing is the one that may meet it.
        const double half = std::asin(r / d);
        double bearing =
            std::remainder(std::atan2(y - cy, x - cx) - yaw, kTwoPi);
        int lo = n, hi = -1;
        for (double shift : {-kTwoPi, 0.0, kTwoPi}) {
          const double a = (bearing + shift - half - first) / step;
          const double b = (bearing + shift + half - first) / step;
          if (b < -2.0 || a > n + 1.0) {
            continue;
          }
          lo = std::min(lo, static_cast<int>(std::floor(a)) - 2);
          hi = std::max(hi, static_cast<int>(std::ceil(b)) + 2);
        }
        c.first_ray = std::max(lo, 0);
        c.last_ray = std::min(hi, n - 1);
        if (c.first_ray > c.last_ray) {
          continue;
        }
      }
      candidates_.push_back(c);
    }
  }
  std::sort(
      candidates_.begin(), candidates_.end(),
      [](const Candidate& a, const Candidate& b) { return a.near < b.near; });
}

void ObstacleFan::BinCandidates() {
  const int n = rays();
  std::fill(bin_begin_.begin(), bin_begin_.end(), 0u);
  for (const Candidate& c : candidates_) {
    for (int k = c.first_ray; k <= c.last_ray; ++k) {
      ++bin_begin_[k + 1];
    }
  }
  for (int k = 0; k < n; ++k) {
    bin_begin_[k + 1] += bin_begin_[k];
  }
  binned_.resize(bin_begin_[n]);
  // Filling in order of nearness keeps every bin nearest first.
  bin_next_.assign(bin_begin_.begin(), bin_begin_.end());
  for (uint32_t i = 0; i < candidates_.size(); ++i) {
    for (int k = candidates_[i].first_ray; k <= candidates_[i].last_ray; ++k) {
      binned_[bin_next_[k]++] = i;
    }
  }
}

void ObstacleFan::CastRay(const World& world, int k, double cx, double cy,
                          double yaw, float range) {
  // The same segment, and for each fixture the same input, as Box2D's
  // world ray cast from `from` to `to` gives it.
  const b2Vec2 from(static_cast<float>(cx), static_cast<float>(cy));
  const double a = yaw + azimuth_[k];
  const b2Vec2 to(from.x + range * static_cast<float>(std::cos(a)),
                  from.y + range * static_cast<float>(std::sin(a)));
  b2RayCastInput input{from, to, 1.0f};
  b2RayCastInput back{to, from, 1.0f};
  float clip = 1.0f;
  hits_.clear();
  for (uint32_t j = bin_begin_[k]; j < bin_begin_[k + 1]; ++j) {
    const Candidate& c = candidates_[binned_[j]];
    if (c.near > clip * range + 1e-3f) {
      break;  // This and every later one lie beyond the clip.
    }
    input.maxFraction = clip;
    b2RayCastOutput out;
    if (!c.fixture->RayCast(&out, input, 0)) {
      continue;
    }
    const float fraction = out.fraction;
    // Where the ray leaves the fixture (cast back from the far end) is the
    // far edge of a prism's top, which only a prism lower than the camera
    // shows. A taller one's side hides everything behind it, so its exit
    // changes no pixel: it only merged touching pieces, which are hidden
    // behind the first.
    float exit = fraction;
    if (static_cast<float>(c.tag->height) < camera_height_) {
      exit = 1.0f;
      if (c.fixture->RayCast(&out, back, 0)) {
        exit = 1.0f - out.fraction;
      }
    }
    hits_.push_back(
        {fraction * range, std::max(exit, fraction) * range, c.fixture});
    const float enter = fraction * range;
    if (camera_height_ + max_slope_[k] * enter <= c.tag->height) {
      clip = std::min(clip, fraction);
      if (clip == 0.0f) {
        break;  // Box2D ends the query when the callback returns 0.
      }
    }
  }
  std::sort(hits_.begin(), hits_.end(),
            [](const Hit& a, const Hit& b) { return a.enter < b.enter; });
  AppendIntervals(world);
}

void ObstacleFan::AppendIntervals(const World& world) {
  // Touching pieces of one obstacle (a triangulated polygon) count once;
  // merging touching prisms of equal class and height changes no pixel.
  const size_t first = intervals_.size();
  for (const Hit& hit : hits_) {
    const BodyTag& tag = world.TagOf(hit.fixture);
    if (intervals_.size() > first) {
      FanInterval& last = intervals_.back();
      // `highest` holds the far edge while merging; finished below.
      if (last.class_id == tag.class_id &&
          last.height == static_cast<float>(tag.height) &&
          hit.enter <= last.highest + 1e-4f) {
        last.highest = std::max(last.highest, hit.exit);
        continue;
      }
    }
    intervals_.push_back({hit.enter, static_cast<float>(tag.height), 0.0f, 0.0f,
                          hit.exit, tag.class_id});
  }
  // As slope windows: a ray of slope s is at height h + s d at distance d.
  for (size_t i = first; i < intervals_.size(); ++i) {
    FanInterval& in = intervals_[i];
    const float exit = in.highest;
    const float enter = std::max(in.enter, 1e-4f);
    in.enter = enter;
    in.lowest = -camera_height_ / enter;  // Lower rays meet the ground first.
    in.side = (in.height - camera_height_) / enter;
    // Below the camera, rays over the near top edge come down onto the
    // top until the far edge.
    in.highest = in.height < camera_height_
                     ? (in.height - camera_height_) / std::max(exit, enter)
                     : in.side;
  }
}

void ObstacleFan::Cast(const World& world) {
  const Pose2 pose = world.robot_pose();
  const Eigen::Vector2d origin =
      pose.Apply(Eigen::Vector2d(mount_forward_, 0.0));
  const Scenario& s = world.scenario();
  const float range =
      static_cast<float>(s.arena_size.norm() + 2.0 * s.wall_thickness + 1.0);
  // The rays start where the old world query started them: at the
  // camera centre rounded to float.
  const double cx = static_cast<float>(origin.x());
  const double cy = static_cast<float>(origin.y());
  CollectCandidates(world, cx, cy, pose.yaw);
  BinCandidates();
  intervals_.clear();
  for (int k = 0; k < rays(); ++k) {
    ray_begin_[k] = static_cast<uint32_t>(intervals_.size());
    CastRay(world, k, origin.x(), origin.y(), pose.yaw, range);
  }
  ray_begin_[rays()] = static_cast<uint32_t>(intervals_.size());
}

}  // namespace povbench
