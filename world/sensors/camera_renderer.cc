#include "world/sensors/camera_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace povbench {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

using BinPixel = CameraTables::BinPixel;

// A counting sort of the pixels by (band, ray), then each short run by
// slope.
void SortPixelsIntoBands(const std::vector<uint16_t>& pixel_ray,
                         const std::vector<float>& slope, int fan_rays,
                         CameraTables* t) {
  const int w = t->camera.width();
  const int h = t->camera.height();
  const int band_rows = t->band_rows;
  const int bands = (h + band_rows - 1) / band_rows;
  auto run_of = [&](int v, size_t i) {
    return static_cast<size_t>((h - 1 - v) / band_rows) * fan_rays +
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
      pixels[next[run_of(v, i)]++] = {static_cast<uint32_t>(i), slope[i]};
    }
  }
  t->run_slopes.assign(run_begin.size() - 1, {0.0f, 0.0f});
  for (size_t r = 0; r + 1 < run_begin.size(); ++r) {
    if (run_begin[r] == run_begin[r + 1]) {
      continue;
    }
    std::sort(pixels.begin() + run_begin[r], pixels.begin() + run_begin[r + 1],
              [](const BinPixel& a, const BinPixel& b) {
                return a.slope < b.slope ||
                       (a.slope == b.slope && a.index < b.index);
              });
    t->run_slopes[r] = {pixels[run_begin[r]].slope,
                        pixels[run_begin[r + 1] - 1].slope};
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
  t->band_rows = std::clamp(CameraTables::kBandPixels / w, 1, h);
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
  t->inverse_horizontal.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t index = t->band_pixels[i].index;
    t->inverse_horizontal[i] = 1.0f / std::hypot(t->row_forward[index / w],
                                                 t->column_offset[index % w]);
  }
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
  const int band_rows = tables_->band_rows;
  for (int band = 0; band * band_rows < h; ++band) {
    const int end_row = h - band * band_rows;
    FillBackground(world, terrain, std::max(0, end_row - band_rows), end_row,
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
  // Everything the loop reads is in locals: its byte stores to the labels
  // may alias any object, which would make the compiler reload members.
  const float cam_h = static_cast<float>(camera().mount_height());
  const float depth_range = static_cast<float>(camera().depth_range());
  uint8_t* const labels = frame->labels.ptr<uint8_t>();
  float* const depth = kDepth ? frame->depth.ptr<float>() : nullptr;
  const float* const inverse_horizontal = tables_->inverse_horizontal.data();
  const FanInterval* const intervals = fan_.intervals().data();
  const int rays = fan_.rays();
  const size_t first_run = static_cast<size_t>(band) * rays;
  const uint32_t* const runs = tables_->run_begin.data() + first_run;
  const CameraTables::RunSlopes* const run_slopes =
      tables_->run_slopes.data() + first_run;
  const BinPixel* const pixels = tables_->band_pixels.data();
  BinWalk* const walks = walks_.data();
  for (int k = 0; k < rays; ++k) {
    BinWalk& walk = walks[k];
    if (runs[k] == runs[k + 1] || run_slopes[k].lowest > walk.highest ||
        run_slopes[k].highest < walk.lowest) {
      // Over every interval, or under the ground in front of the first
      // (or no pixel here): the background.
      continue;
    }
    const BinPixel* pixel = pixels + runs[k];
    const BinPixel* const run_end = pixels + runs[k + 1];
    const uint32_t end = fan_.begin(k + 1);
    uint32_t j = pixel->slope < walk.slope ? fan_.begin(k) : walk.next;

    float last = walk.slope;
    while (pixel != run_end) {
      // Every interval before j was passed over by a ray of a slope not
      // above this one, so this one passes over it too.
      last = pixel->slope;
      while (j < end && last > intervals[j].highest) {
        ++j;  // Over it.
      }
      if (j == end) {
        break;  // Over every interval: the background from here on.
      }
      // This pixel and the next ones up to the interval's highest slope
      // stop at it (a copy: the byte stores below may alias it). In rising
      // slope, the ground comes first (and before every farther interval),
      // then the interval.
      const FanInterval in = intervals[j];
      while (pixel != run_end && pixel->slope < in.lowest) {
        ++pixel;
      }
      for (; pixel != run_end && pixel->slope <= in.highest; ++pixel) {
        const uint32_t index = pixel->index;
        labels[index] = in.class_id;
        if constexpr (kDepth) {
          // The side at `enter`, or down onto the top at (H - h) / slope.
          const float slope = pixel->slope;
          const float range =
              slope <= in.side ? in.enter : (in.height - cam_h) / slope;
          const float d = range * inverse_horizontal[pixel - pixels];
          depth[index] = d <= depth_range ? d : 0.0f;
        }
      }
      if (pixel == run_end) {
        last = run_end[-1].slope;
      }
    }
    walk.next = j;
    walk.slope = last;
  }
}

}  // namespace povbench
