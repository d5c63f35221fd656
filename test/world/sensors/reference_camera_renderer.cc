#include "test/world/sensors/reference_camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/box2d.h>

namespace povbench {

using Eigen::Vector2d;
using Eigen::Vector3d;

ReferenceCameraRenderer::ReferenceCameraRenderer(const CameraModel& camera,
                                                 int fan_rays)
    : camera_(camera),
      fan_rays_(fan_rays > 0 ? fan_rays : std::max(camera.width(), 2)) {
  const int w = camera_.width();
  const int h = camera_.height();
  // RayInBody(u, v) = (c - t sin p, -a, -t cos p - sin p) with a = (u -
  // cx) / fx and t = (v - cy) / fy: a per-column and two per-row terms.
  row_forward_.resize(h);
  row_down_.resize(h);
  column_offset_.resize(w);
  for (int v = 0; v < h; ++v) {
    const Vector3d ray = camera_.RayInBody(camera_.cx(), v + 0.5);
    row_forward_[v] = static_cast<float>(ray.x());
    row_down_[v] = static_cast<float>(ray.z());
  }
  for (int u = 0; u < w; ++u) {
    column_offset_[u] =
        static_cast<float>(-camera_.RayInBody(u + 0.5, camera_.cy()).y());
  }
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> azimuth(n);
  std::vector<float> slope(n);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const Vector3d ray = camera_.RayInBody(u + 0.5, v + 0.5);
      azimuth[i] = std::atan2(ray.y(), ray.x());
      slope[i] = static_cast<float>(ray.z() / std::hypot(ray.x(), ray.y()));
      lo = std::min(lo, azimuth[i]);
      hi = std::max(hi, azimuth[i]);
    }
  }
  azimuth_min_ = lo;
  azimuth_step_ = (hi - lo) / (fan_rays_ - 1);
  ray_azimuth_.resize(fan_rays_);
  for (int k = 0; k < fan_rays_; ++k) {
    ray_azimuth_[k] = azimuth_min_ + k * azimuth_step_;
  }
  ray_max_slope_.assign(fan_rays_, -std::numeric_limits<float>::infinity());
  pixel_slope_ = slope;
  pixel_inverse_horizontal_.resize(n);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      pixel_inverse_horizontal_[static_cast<size_t>(v) * w + u] =
          1.0f / std::hypot(row_forward_[v], column_offset_[u]);
    }
  }
  pixel_ray_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int k = std::clamp(static_cast<int>(std::lround(
                                 (azimuth[i] - azimuth_min_) / azimuth_step_)),
                             0, fan_rays_ - 1);
    pixel_ray_[i] = static_cast<uint16_t>(k);
    ray_max_slope_[k] = std::max(ray_max_slope_[k], slope[i]);
  }
  ray_begin_.resize(fan_rays_ + 1);
}

namespace {

// Collects every obstacle a 2-D ray crosses, with where it enters and
// leaves, and clips the ray behind any obstacle that hides all that lies
// beyond it.
class FanRayCallback : public b2RayCastCallback {
 public:
  struct Hit {
    float enter;
    float exit;
    const b2Fixture* fixture;
  };

  FanRayCallback(const World& world, const b2Vec2& from, const b2Vec2& to,
                 float range, float camera_height, float max_slope,
                 std::vector<Hit>* hits)
      : world_(world),
        from_(from),
        to_(to),
        range_(range),
        camera_height_(camera_height),
        max_slope_(max_slope),
        hits_(hits) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/,
                      const b2Vec2& /*normal*/, float fraction) override {
    const BodyTag& tag = world_.TagOf(fixture);
    if (tag.is_robot) {
      return -1.0f;  // The camera does not see the robot itself.
    }
    // Where the ray leaves the fixture: cast it back from the far end.
    b2RayCastInput back;
    back.p1 = to_;
    back.p2 = from_;
    back.maxFraction = 1.0f;
    b2RayCastOutput out;
    float exit = 1.0f;
    if (fixture->RayCast(&out, back, 0)) {
      exit = 1.0f - out.fraction;
    }
    hits_->push_back(
        {fraction * range_, std::max(exit, fraction) * range_, fixture});
    const float enter = fraction * range_;
    if (camera_height_ + max_slope_ * enter <= tag.height) {
      clip_ = std::min(clip_, fraction);
    }
    return clip_;
  }

 private:
  const World& world_;
  b2Vec2 from_;
  b2Vec2 to_;
  float range_;
  float camera_height_;
  float max_slope_;
  std::vector<Hit>* hits_;
  float clip_ = 1.0f;
};

}  // namespace

void ReferenceCameraRenderer::CastFan(const World& world) {
  const Pose2 pose = world.robot_pose();
  const Vector2d origin = pose.Apply(Vector2d(camera_.mount_forward(), 0.0));
  const Scenario& s = world.scenario();
  const float range =
      static_cast<float>(s.arena_size.norm() + 2.0 * s.wall_thickness + 1.0);
  const b2Vec2 from(static_cast<float>(origin.x()),
                    static_cast<float>(origin.y()));
  std::vector<FanRayCallback::Hit> hits;
  struct Span {
    float enter;
    float exit;
    float height;
    uint8_t fixture_class;
  };
  std::vector<Span> merged;
  const float camera_height = static_cast<float>(camera_.mount_height());
  intervals_.clear();
  for (int k = 0; k < fan_rays_; ++k) {
    ray_begin_[k] = static_cast<uint32_t>(intervals_.size());
    const double a = pose.yaw + ray_azimuth_[k];
    const b2Vec2 to(from.x + range * static_cast<float>(std::cos(a)),
                    from.y + range * static_cast<float>(std::sin(a)));
    hits.clear();
    FanRayCallback callback(world, from, to, range,
                            static_cast<float>(camera_.mount_height()),
                            ray_max_slope_[k], &hits);
    world.box2d().RayCast(&callback, from, to);
    std::sort(hits.begin(), hits.end(),
              [](const auto& a, const auto& b) { return a.enter < b.enter; });
    // Touching pieces of one obstacle (a triangulated polygon) count once;
    // merging touching prisms of equal class and height changes no pixel.
    merged.clear();
    for (const auto& hit : hits) {
      const BodyTag& tag = world.TagOf(hit.fixture);
      if (!merged.empty() && merged.back().fixture_class == tag.class_id &&
          merged.back().height == static_cast<float>(tag.height) &&
          hit.enter <= merged.back().exit + 1e-4f) {
        merged.back().exit = std::max(merged.back().exit, hit.exit);
        continue;
      }
      merged.push_back(
          {hit.enter, hit.exit, static_cast<float>(tag.height), tag.class_id});
    }
    // As slope windows: a ray of slope s is at height h + s d at distance d.
    for (const Span& m : merged) {
      const float enter = std::max(m.enter, 1e-4f);
      Interval in;
      in.enter = enter;
      in.height = m.height;
      in.class_id = m.fixture_class;
      in.lowest = -camera_height / enter;  // Lower rays meet the ground first.
      in.side = (m.height - camera_height) / enter;
      // Below the camera, rays over the near top edge come down onto the
      // top until the far edge.
      in.highest = m.height < camera_height
                       ? (m.height - camera_height) / std::max(m.exit, enter)
                       : in.side;
      intervals_.push_back(in);
    }
  }
  ray_begin_[fan_rays_] = static_cast<uint32_t>(intervals_.size());
}

void ReferenceCameraRenderer::Render(const World& world,
                                     const TerrainMap& terrain,
                                     CameraFrame* frame) {
  const int w = camera_.width();
  const int h = camera_.height();
  frame->labels.create(h, w, CV_8U);
  frame->depth.create(h, w, CV_32F);
  CastFan(world);

  const Pose2 pose = world.robot_pose();
  const float cam_h = static_cast<float>(camera_.mount_height());
  const float cam_x = static_cast<float>(camera_.mount_forward());
  const float depth_range = static_cast<float>(camera_.depth_range());
  const bool flat_ground = !terrain.has_regions();
  const uint8_t ground = terrain.ground_class();
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const Interval* intervals = intervals_.data();
  for (int v = 0; v < h; ++v) {
    uint8_t* labels = frame->labels.ptr<uint8_t>(v);
    float* depth = frame->depth.ptr<float>(v);
    const uint16_t* rays = pixel_ray_.data() + static_cast<size_t>(v) * w;
    const float* slopes = pixel_slope_.data() + static_cast<size_t>(v) * w;
    const float* inverse_horizontal =
        pixel_inverse_horizontal_.data() + static_cast<size_t>(v) * w;
    const float forward = row_forward_[v];
    const float down = row_down_[v];
    // Rays of this row meet the ground (down < 0) after ground_t units of
    // optical depth, at (cam_x + ground_t forward, -ground_t offset) in B.
    const bool sees_ground = down < 0.0f;
    const float ground_t = sees_ground ? cam_h / -down : 0.0f;
    for (int u = 0; u < w; ++u) {
      const float slope = slopes[u];
      const uint32_t end = ray_begin_[rays[u] + 1];
      uint8_t label = kSkyClass;
      float d = 0.0f;  // Optical depth; 0 = no return.
      bool hit = false;
      for (uint32_t j = ray_begin_[rays[u]]; j < end; ++j) {
        const Interval& in = intervals[j];
        if (slope < in.lowest) {
          break;  // The ground comes first (and before every farther one).
        }
        if (slope > in.highest) {
          continue;  // Over it.
        }
        label = in.class_id;
        // The side at `enter`, or down onto the top at (H - h) / slope.
        const float range =
            slope <= in.side ? in.enter : (in.height - cam_h) / slope;
        d = range * inverse_horizontal[u];
        hit = true;
        break;
      }
      if (!hit && sees_ground) {
        if (flat_ground) {
          label = ground;
        } else {
          const double gx = cam_x + ground_t * forward;
          const double gy = -ground_t * column_offset_[u];
          label = terrain.ClassAt(
              {pose.x + c * gx - s * gy, pose.y + s * gx + c * gy});
        }
        d = ground_t;
        hit = true;
      }
      labels[u] = label;
      depth[u] = d <= depth_range ? d : 0.0f;
    }
  }
}

}  // namespace povbench
