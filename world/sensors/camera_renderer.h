#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "world/scenario/semantic_classes.h"
#include "world/sensors/camera_model.h"
#include "world/sensors/obstacle_fan.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {

// One camera frame: the label image (CV_8U class ids) and the depth image
// (CV_32F metres along the optical axis, 0 beyond depth_range or on sky).
struct CameraFrame {
  cv::Mat labels;
  cv::Mat depth;
};

// Which images Render() writes: the labels always (the segmentation model
// and the mask come from them), the depth only when asked for (a planner's
// needs().depth), since it is most of a frame's bytes.
struct FrameParts {
  bool depth = true;
};

// What a renderer precomputes from its camera alone: each pixel's ray
// constants, sorted for the band walk (below), and the fan's azimuth bins.
// Immutable once built, so every renderer of one camera shares one
// (episodes, threads, VectorEnv environments): at 640 x 480 it is about
// 5 MB and takes tens of milliseconds to build.
struct CameraTables {
  // About how many pixels a band has (its rows are band_rows). Measured
  // (BM_CameraRender at 160 x 120 to 1280 x 960): 8-row bands at 640 x 480
  // cost a third more than 64-row ones, since each (band, ray) run costs a
  // start and most runs are a few pixels; beyond about 40k pixels the
  // band's part of the frame leaves the second-level cache.
  static constexpr int kBandPixels = 40960;

  // A pixel of a bin: where it is in the image (row-major) and its slope.
  struct BinPixel {
    uint32_t index;
    float slope;
  };
  // The least and the greatest slope of a run, so that the walk can pass a
  // run that meets no interval without reading its pixels.
  struct RunSlopes {
    float lowest;
    float highest;
  };

  CameraSpec spec;
  CameraModel camera;
  int band_rows = 1;
  // Per row and per column: the ray direction in B is (row_forward[v],
  // -column_offset[u], row_down[v]) (optical component 1), from which
  // slope, depth and ground point follow.
  std::vector<float> row_forward;
  std::vector<float> row_down;
  std::vector<float> column_offset;
  // Every pixel once, by band (bottom up), then fan ray, then slope: the
  // pixels of band b and ray k are run_begin[b * rays + k] ..
  // run_begin[b * rays + k + 1].
  std::vector<BinPixel> band_pixels;
  std::vector<uint32_t> run_begin;
  std::vector<RunSlopes> run_slopes;  // Per run (0, 0 when empty).
  // Per pixel, in band_pixels' order: 1 / the horizontal length of its ray
  // direction (optical component 1), which turns horizontal distance into
  // optical depth. Apart from band_pixels because only the pixels that see
  // an obstacle in a depth frame read it: a mask-only frame streams 8 bytes
  // a pixel instead of 12.
  std::vector<float> inverse_horizontal;
  // The fan's rays: their azimuths and the steepest pixel ray of each bin.
  std::vector<double> ray_azimuth;
  std::vector<float> ray_max_slope;
};

// `fan_rays` 0 means one ray per image column.
std::shared_ptr<const CameraTables> MakeCameraTables(const CameraSpec& spec,
                                                     int fan_rays = 0);

// The ray-cast pinhole camera. Obstacles are vertical prisms of their
// height; a pixel sees the first prism its 3-D ray enters (its side, or its
// top when the ray comes down onto it), else the ground and the terrain
// class where the ray meets it, else sky.
//
// How: the camera is fixed on the robot, so each pixel's azimuth, its
// slope (height change per horizontal metre) and its ground distance are
// constants, computed once (CameraTables). Each frame casts a fan of 2-D
// rays (ObstacleFan), one per azimuth bin, collecting every obstacle
// interval along it. The image is then made in bands of rows (about 40k
// pixels each), bottom up, so that what a band writes stays in the cache:
// the band starts as its
// background (the ground, or the terrain class where the ray meets it,
// below the horizon; the sky above); then each bin's pixels in the band,
// in rising slope, walk the bin's intervals. A ray of a higher slope
// passes over everything a lower one of its bin passed over, so each bin
// keeps one pointer into its intervals that, while slopes rise, only moves
// forward: about one step a pixel instead of one per interval in front.
class CameraRenderer {
 public:
  // Builds its own tables; `fan_rays` 0 means one ray per image column.
  explicit CameraRenderer(const CameraSpec& spec, int fan_rays = 0);
  // Shares tables built once for the camera.
  explicit CameraRenderer(std::shared_ptr<const CameraTables> tables);

  // Renders the view from the robot's current pose. Not thread-safe: each
  // thread uses its own renderer. Without `parts.depth`, frame->depth is
  // left as it was.
  void Render(const World& world, const TerrainMap& terrain, CameraFrame* frame,
              FrameParts parts = {});

  const CameraModel& camera() const { return tables_->camera; }

 private:
  using BinPixel = CameraTables::BinPixel;

  // Where a bin's walk of its intervals stands: the pointer and the slope
  // of the last pixel that moved it (a lower slope starts again).
  struct BinWalk {
    uint32_t next;
    float slope;
    float lowest;   // Lower rays meet the ground before any interval.
    float highest;  // The highest slope any interval of the bin stops.
  };

  void FillBackground(const World& world, const TerrainMap& terrain,
                      int first_row, int end_row, CameraFrame* frame,
                      bool depth) const;
  template <bool kDepth>
  void WalkBand(int band, CameraFrame* frame);

  std::shared_ptr<const CameraTables> tables_;
  ObstacleFan fan_;
  std::vector<BinWalk> walks_;  // Per fan ray, per frame.
};

}  // namespace povbench
