#include "world/sensors/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace povbench {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

using BinPixel = CameraTables::BinPixel;
constexpr int kBandRows = CameraTables::kBandRows;

// A counting sort of the pixels by (band, ray), then each short run by
// slope.
void SortPixelsIntoBands(const std::vector<uint16_t>& pixel_ray,
                         const std::vector<float>& slope, int fan_rays,
                         CameraTables* t) {
  const int w = t->camera.width();
  const int h = t->camera.height();
  const int bands = (h + kBandRows - 1) / kBandRows;
  auto run_of = [&](int v, size_t i) {
    return static_cast<size_t>((h - 1 - v) / kBandRows) * fan_rays +
           pixel_ray[i];
  };
  std::vector<uint32_t>& run_begin = t->run_begin;
  run_begin.assign(static_cast<size_t>(bands) * fan_rays + 1, 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      ++run_begin[run_of(v, static_cast<size_t>(v) * w + u) + 1];
    }
  }
  for (size_t r = 1; r < run_begin.size(); ++r) {
    run_begin[r] += run_begin[r - 1];
  }
  std::vector<BinPixel>& pixels = t->band_pixels;
  pixels.resize(static_cast<size_t>(w) * h);
  std::vector<uint32_t> next(run_begin.begin(), run_begin.end() - 1);
  for (int v = h - 1; v >= 0; --v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      pixels[next[run_of(v, i)]++] = {
          static_cast<uint32_t>(i), slope[i],
          1.0f / std::hypot(t->row_forward[v], t->column_offset[u])};
    }
  }
  for (size_t r = 0; r + 1 < run_begin.size(); ++r) {
    std::sort(pixels.begin() + run_begin[r], pixels.begin() + run_begin[r + 1],
              [](const BinPixel& a, const BinPixel& b) {
                return a.slope < b.slope ||
                       (a.slope == b.slope && a.index < b.index);
              });
  }
}

}  // namespace

std::shared_ptr<const CameraTables> MakeCameraTables(const CameraSpec& spec,
                                                     int fan_rays_in) {
  auto t = std::make_shared<CameraTables>(
      CameraTables{.spec = spec, .camera = CameraModel(spec)});
  const CameraModel& camera = t->camera;
  const int fan_rays =
      fan_rays_in > 0 ? fan_rays_in : std::max(camera.width(), 2);
  const int w = camera.width();
  const int h = camera.height();
  // RayInBody(u, v) = (c - t sin p, -a, -t cos p - sin p) with a = (u -
  // cx) / fx and t = (v - cy) / fy: a per-column and two per-row terms.
  t->row_forward.resize(h);
  t->row_down.resize(h);
  t->column_offset.resize(w);
  for (int v = 0; v < h; ++v) {
    const Vector3d ray = camera.RayInBody(camera.cx(), v + 0.5);
    t->row_forward[v] = static_cast<float>(ray.x());
    t->row_down[v] = static_cast<float>(ray.z());
  }
  for (int u = 0; u < w; ++u) {
    t->column_offset[u] =
        static_cast<float>(-camera.RayInBody(u + 0.5, camera.cy()).y());
  }
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> azimuth(n);
  std::vector<float> slope(n);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const Vector3d ray = camera.RayInBody(u + 0.5, v + 0.5);
      azimuth[i] = std::atan2(ray.y(), ray.x());
      slope[i] = static_cast<float>(ray.z() / std::hypot(ray.x(), ray.y()));
      lo = std::min(lo, azimuth[i]);
      hi = std::max(hi, azimuth[i]);
    }
  }
  const double azimuth_min = lo;
  const double azimuth_step = (hi - lo) / (fan_rays - 1);
  t->ray_azimuth.resize(fan_rays);
  for (int k = 0; k < fan_rays; ++k) {
    t->ray_azimuth[k] = azimuth_min + k * azimuth_step;
  }
  t->ray_max_slope.assign(fan_rays, -std::numeric_limits<float>::infinity());
  std::vector<uint16_t> pixel_ray(n);
  for (size_t i = 0; i < n; ++i) {
    const int k = std::clamp(static_cast<int>(std::lround(
                                 (azimuth[i] - azimuth_min) / azimuth_step)),
                             0, fan_rays - 1);
    pixel_ray[i] = static_cast<uint16_t>(k);
    t->ray_max_slope[k] = std::max(t->ray_max_slope[k], slope[i]);
  }
  SortPixelsIntoBands(pixel_ray, slope, fan_rays, t.get());
  return t;
}

CameraRenderer::CameraRenderer(const CameraSpec& spec, int fan_rays)
    : CameraRenderer(MakeCameraTables(spec, fan_rays)) {}

CameraRenderer::CameraRenderer(std::shared_ptr<const CameraTables> tables)
    : tables_(std::move(tables)),
      fan_(tables_->ray_azimuth, tables_->ray_max_slope,
           tables_->camera.mount_forward(), tables_->camera.mount_height()),
      walks_(tables_->ray_azimuth.size()) {}

void CameraRenderer::Render(const World& world, const TerrainMap& terrain,
                            CameraFrame* frame, FrameParts parts) {
  const int h = camera().height();
  frame->labels.create(h, camera().width(), CV_8U);
  if (parts.depth) {
    frame->depth.create(h, camera().width(), CV_32F);
  }
  fan_.Cast(world);
  const std::vector<FanInterval>& intervals = fan_.intervals();
  for (int k = 0; k < fan_.rays(); ++k) {
    BinWalk& walk = walks_[k];
    walk = {fan_.begin(k), -std::numeric_limits<float>::infinity(),
            std::numeric_limits<float>::infinity(),
            -std::numeric_limits<float>::infinity()};
    if (fan_.begin(k) < fan_.begin(k + 1)) {
      // Nearer intervals have lower `lowest`: the first one's is the least.
      walk.lowest = intervals[fan_.begin(k)].lowest;
    }
    for (uint32_t j = fan_.begin(k); j < fan_.begin(k + 1); ++j) {
      walk.highest = std::max(walk.highest, intervals[j].highest);
    }
  }
  for (int band = 0; band * kBandRows < h; ++band) {
    const int end_row = h - band * kBandRows;
    FillBackground(world, terrain, std::max(0, end_row - kBandRows), end_row,
                   frame, parts.depth);
    if (parts.depth) {
      WalkBand<true>(band, frame);
    } else {
      WalkBand<false>(band, frame);
    }
  }
}

void CameraRenderer::FillBackground(const World& world,
                                    const TerrainMap& terrain, int first_row,
                                    int end_row, CameraFrame* frame,
                                    bool depth) const {
  const Pose2 pose = world.robot_pose();
  const float cam_h = static_cast<float>(camera().mount_height());
  const float cam_x = static_cast<float>(camera().mount_forward());
  const float depth_range = static_cast<float>(camera().depth_range());
  const uint8_t ground = terrain.ground_class();
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  const int w = camera().width();
  for (int v = first_row; v < end_row; ++v) {
    uint8_t* labels = frame->labels.ptr<uint8_t>(v);
    const float forward = tables_->row_forward[v];
    const float down = tables_->row_down[v];
    // Rays of this row meet the ground (down < 0) after ground_t units of
    // optical depth, at (cam_x + ground_t forward, -ground_t offset) in B.
    const bool sees_ground = down < 0.0f;
    const float ground_t = sees_ground ? cam_h / -down : 0.0f;
    if (sees_ground && terrain.has_regions()) {
      for (int u = 0; u < w; ++u) {
        const double gx = cam_x + ground_t * forward;
        const double gy = -ground_t * tables_->column_offset[u];
        labels[u] = terrain.ClassAt(
            {pose.x + c * gx - s * gy, pose.y + s * gx + c * gy});
      }
    } else {
      std::memset(labels, sees_ground ? ground : kSkyClass, w);
    }
    if (depth) {
      float* row = frame->depth.ptr<float>(v);
      std::fill(row, row + w, ground_t <= depth_range ? ground_t : 0.0f);
    }
  }
}

template <bool kDepth>
void CameraRenderer::WalkBand(int band, CameraFrame* frame) {
  const float cam_h = static_cast<float>(camera().mount_height());
  const float depth_range = static_cast<float>(camera().depth_range());
  uint8_t* labels = frame->labels.ptr<uint8_t>();
  float* depth = kDepth ? frame->depth.ptr<float>() : nullptr;
  const FanInterval* intervals = fan_.intervals().data();
  const int rays = fan_.rays();
  const uint32_t* runs =
      tables_->run_begin.data() + static_cast<size_t>(band) * rays;
  for (int k = 0; k < rays; ++k) {
    const BinPixel* pixel = tables_->band_pixels.data() + runs[k];
    const BinPixel* const run_end = tables_->band_pixels.data() + runs[k + 1];
    BinWalk& walk = walks_[k];
    if (pixel == run_end || pixel->slope > walk.highest ||
        run_end[-1].slope < walk.lowest) {
      // Over every interval, or under the ground in front of the first
      // (or no pixel here): the background.
      continue;
    }
    const uint32_t end = fan_.begin(k + 1);
    uint32_t j = pixel->slope < walk.slope ? fan_.begin(k) : walk.next;

    float last = walk.slope;
    for (; pixel != run_end; ++pixel) {
      const float slope = pixel->slope;
      // Every interval before j was passed over by a ray of a slope not
      // above this one, so this one passes over it too.
      while (j < end && slope > intervals[j].highest) {
        ++j;  // Over it.
      }
      last = slope;
      if (j == end) {
        break;  // Over every interval: the background from here on.
      }
      const FanInterval& in = intervals[j];
      if (slope < in.lowest) {
        continue;  // The ground comes first (and before every farther one).
      }
      labels[pixel->index] = in.class_id;
      if constexpr (kDepth) {
        // The side at `enter`, or down onto the top at (H - h) / slope.
        const float range =
            slope <= in.side ? in.enter : (in.height - cam_h) / slope;
        const float d = range * pixel->inverse_horizontal;
        depth[pixel->index] = d <= depth_range ? d : 0.0f;
      }
    }
    walk.next = j;
    walk.slope = last;
  }
}

void NavigabilityMask(const cv::Mat& labels, const NavigableTable& table,
                      cv::Mat* mask) {
  // cv::LUT on bytes is a scalar loop in Debian's OpenCV (a tenth of a
  // paper run's time); a scene has a few navigable classes, and one
  // vectorised compare per class costs a fraction of it. The few classes
  // that differ from the majority are compared, then the mask inverted if
  // they were the non-navigable ones.
  std::vector<uint8_t> navigable;
  std::vector<uint8_t> blocked;
  for (int i = 0; i < 256; ++i) {
    (table[i] ? navigable : blocked).push_back(static_cast<uint8_t>(i));
  }
  const bool invert = blocked.size() < navigable.size();
  const std::vector<uint8_t>& ids = invert ? blocked : navigable;
  constexpr size_t kMaxCompares = 4;
  if (ids.size() > kMaxCompares) {
    cv::Mat lut(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i) {
      lut.at<uint8_t>(i) = table[i] ? 255 : 0;
    }
    cv::LUT(labels, lut, *mask);
    return;
  }
  mask->create(labels.size(), CV_8U);
  mask->setTo(0);
  cv::Mat hits;
  for (uint8_t id : ids) {
    cv::compare(labels, id, hits, cv::CMP_EQ);
    cv::bitwise_or(*mask, hits, *mask);
  }
  if (invert) {
    cv::bitwise_not(*mask, *mask);
  }
}

cv::Mat NavigabilityMask(const cv::Mat& labels, const NavigableTable& table) {
  cv::Mat mask;
  NavigabilityMask(labels, table, &mask);
  return mask;
}

}  // namespace povbench
