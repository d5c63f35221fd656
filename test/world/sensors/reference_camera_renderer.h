#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "world/sensors/camera_model.h"
#include "world/sensors/camera_renderer.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {

// The ray-cast camera as it was before it was made faster,
// kept verbatim as the reference the renderer must match pixel for pixel
// (reference_camera_test.cc). Test-only: nothing in the product uses it.
//
// The ray-cast pinhole camera. Obstacles are vertical prisms of their
// height; a pixel sees the first prism its 3-D ray enters (its side, or its
// top when the ray comes down onto it), else the ground and the terrain
// class where the ray meets it, else sky.
//
// How: the camera is fixed on the robot, so each pixel's azimuth, its
// slope (height change per horizontal metre) and its ground distance are
// constants, computed once. Each frame casts a fan of 2-D rays through
// Box2D's broad-phase, one per azimuth bin, collecting every obstacle
// interval [enter, exit] along it; each pixel then walks the few intervals
// of its bin. A ray stops early behind an obstacle that is taller than
// every pixel ray of its bin at that distance, since nothing behind it can
// be seen.
class ReferenceCameraRenderer {
 public:
  // `fan_rays` 0 means one ray per image column.
  explicit ReferenceCameraRenderer(const CameraModel& camera, int fan_rays = 0);

  // Renders the view from the robot's current pose. Not thread-safe: each
  // thread uses its own renderer.
  void Render(const World& world, const TerrainMap& terrain,
              CameraFrame* frame);

  const CameraModel& camera() const { return camera_; }

 private:
  // An obstacle along a fan ray, as the range of pixel slopes (height
  // change per horizontal metre) whose 3-D rays it stops: slopes in
  // [lowest, side] hit its side at `enter`; slopes in (side, highest] come
  // down onto its top. Rays below `lowest` meet the ground first.
  struct Interval {
    float enter;  // Horizontal distance from the camera, m.
    float height;
    float lowest;
    float side;
    float highest;
    uint8_t class_id;
  };

  void CastFan(const World& world);

  CameraModel camera_;
  int fan_rays_;
  double azimuth_min_ = 0.0;
  double azimuth_step_ = 0.0;
  // Per pixel, row-major: its fan ray. Per row and per column: the ray
  // direction in B is (row_forward_[v], -column_offset_[u], row_down_[v])
  // (optical component 1), from which slope, depth and ground point follow.
  std::vector<uint16_t> pixel_ray_;
  std::vector<float> pixel_slope_;
  std::vector<float> pixel_inverse_horizontal_;
  std::vector<float> row_forward_;
  std::vector<float> row_down_;
  std::vector<float> column_offset_;
  // Per fan ray.
  std::vector<double> ray_azimuth_;
  std::vector<float> ray_max_slope_;
  std::vector<uint32_t> ray_begin_;  // Into intervals_, size fan_rays_ + 1.
  std::vector<Interval> intervals_;
};

}  // namespace povbench
