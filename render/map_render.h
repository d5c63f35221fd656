#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "world/scenario/scenario.h"

namespace povbench {

// A trajectory to draw on the map, with its planner's name for the legend.
struct MapTrack {
  std::string label;
  std::vector<Eigen::Vector3d> poses;  // x, y, yaw
  cv::Scalar colour;                   // BGR
  bool failed = false;                 // Draws a cross at its end.
};

struct MapStyle {
  double pixels_per_metre = 20.0;
  int margin = 30;  // px around the arena, for the scale bar and legend.
  bool show_footprint_at_end = true;
  // Drawn above the arena, e.g. "env3, pair 7" (empty: none).
  std::string title;
};

// A top-down map of a scenario: terrain, obstacles in their class colours
// (moving ones at their start and with their paths dashed), the start
// (green disc with a heading tick) and goal (red ring with the tolerance),
// and every track; a legend of all of these beside the 5 m scale bar, and
// the style's title above. North (+y) is up. BGR.
cv::Mat RenderMap(const Scenario& scenario, const Eigen::Vector3d& start,
                  const Eigen::Vector2d& goal,
                  const std::vector<MapTrack>& tracks,
                  const MapStyle& style = MapStyle());

// The colour of the i-th planner in maps and plots, BGR (common/palette.h,
// the one palette of the renders, the page and the plots).
cv::Scalar TrackColour(int i);

// Where a world point lands in an image from RenderMap with this style.
cv::Point2d MapPixel(const Scenario& scenario, const MapStyle& style,
                     const Eigen::Vector2d& world);

}  // namespace povbench
