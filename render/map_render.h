#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "render/canvas.h"
#include "render/map_legend.h"
#include "render/map_style.h"
#include "world/scenario/scenario.h"

namespace povbench {

// A top-down map of a scenario: terrain, obstacles in their class colours
// (moving ones at their start and with their paths dashed), the start
// (green disc with a heading tick) and goal (red ring with the tolerance),
// and every track; a legend of all of these beside the 5 m scale bar, and
// the style's title above. North (+y) is up. Laid out once for a kind of
// canvas (its text metrics), then drawn on one of that kind.
class MapFigure {
 public:
  MapFigure(const Scenario& scenario, const Eigen::Vector3d& start,
            const Eigen::Vector2d& goal, std::vector<MapTrack> tracks,
            const MapStyle& style, const TextMetrics& metrics);

  cv::Size size() const;
  const MapGeometry& geometry() const { return geometry_; }
  // Draws the map with its top left at the canvas's.
  void Draw(Canvas& canvas) const;

 private:
  void DrawTerrain(Canvas& canvas) const;
  void DrawObstacles(Canvas& canvas) const;
  void DrawMovingPath(Canvas& canvas, const Obstacle& o) const;
  void DrawTracks(Canvas& canvas) const;
  void DrawTrackEnd(Canvas& canvas, const MapTrack& t) const;
  void DrawStartAndGoal(Canvas& canvas) const;
  std::vector<cv::Point2d> Pixels(
      const std::vector<Eigen::Vector2d>& world) const;
  bool InView(const ShapeDrawing& drawing) const;

  // The map's width: its view's, or more for a title or a legend entry
  // wider than a narrow (cropped) view.
  static int Width(const Scenario& s, const std::vector<MapTrack>& tracks,
                   const MapStyle& style, const MapGeometry& g,
                   const TextMetrics& metrics);

  const Scenario& scenario_;
  Eigen::Vector3d start_;
  Eigen::Vector2d goal_;
  std::vector<MapTrack> tracks_;
  MapStyle style_;
  MapGeometry geometry_;
  int width_ = 0;
  MapLegend legend_;
};

// The map as a BGR image (OpenCV's drawing).
cv::Mat RenderMap(const Scenario& scenario, const Eigen::Vector3d& start,
                  const Eigen::Vector2d& goal,
                  const std::vector<MapTrack>& tracks,
                  const MapStyle& style = MapStyle());

// The largest scale (px per m) at which the map of `style` (its scale
// aside) fits in `box`, measured by `metrics`.
double MapScaleToFit(const Scenario& scenario,
                     const std::vector<MapTrack>& tracks, MapStyle style,
                     const TextMetrics& metrics, cv::Size box);

// The colour of the i-th planner in maps and plots (common/palette.h, the
// one palette of the renders, the page and the plots).
Rgb TrackColour(int i);

}  // namespace povbench
