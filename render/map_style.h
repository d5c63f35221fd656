#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/palette.h"
#include "world/scenario/scenario.h"

namespace povbench {

// A trajectory to draw on the map, with its planner's name for the legend.
struct MapTrack {
  std::string label;
  std::vector<Eigen::Vector3d> poses;  // x, y, yaw
  Rgb colour;
  bool failed = false;  // Draws a cross at its end.
};

struct MapStyle {
  double pixels_per_metre = 20.0;
  // px around the drawn part of the world, for the title, the scale bar
  // and the legend, at the smallest text (it grows as the text does).
  int margin = 30;
  bool show_footprint_at_end = true;
  // Drawn above the arena, e.g. "env3, pair 7" (empty: none).
  std::string title;
  // The part of the world drawn, in metres (e.g. DrawnBounds' box, for
  // --crop); none: the whole arena.
  std::optional<Eigen::AlignedBox2d> view;
};

// Where a map's pieces go, from its scenario and style: the world box
// drawn, the scale, the text size and the one unit every mark, line and
// gap is a multiple of.
struct MapGeometry {
  Eigen::AlignedBox2d view;
  double pixels_per_metre = 20.0;
  // The legend's and scale bar's font size in px: never under 13.5 px (the
  // smallest that reads), growing with the scale and with the picture's
  // width, so that a map shrunk to a page's column still has readable
  // text.
  double text_size = 13.5;
  double unit = 1.0;  // text_size / 13.5: px per px of the smallest map.
  int margin = 30;
  int width = 0;  // px, the view and its margins (MapFigure may widen it).
  int arena_height = 0;  // px, the view and its margins (legend below).

  cv::Point2d Pixel(const Eigen::Vector2d& world) const;
};

MapGeometry MapGeometryOf(const Scenario& scenario, const MapStyle& style);

// Where a world point lands in a map drawn with this style.
cv::Point2d MapPixel(const Scenario& scenario, const MapStyle& style,
                     const Eigen::Vector2d& world);

}  // namespace povbench
