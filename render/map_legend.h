#pragma once

#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/map_style.h"
#include "world/scenario/scenario.h"

namespace povbench {

// A map's legend entry: the start, the goal, moving obstacles' paths, a
// track.
struct LegendItem {
  enum class Mark { kStart, kGoal, kDashed, kTrack };
  Mark mark = Mark::kTrack;
  std::string label;
  Rgb colour;
};

// The legend follows the 5 m scale bar at the bottom of the map and wraps
// onto lines below when the map is too narrow for it; `at` is each
// entry's mark's left end, y relative to the bar, in px.
struct MapLegend {
  std::vector<LegendItem> items;
  std::vector<cv::Point2d> at;
  int extra_lines = 0;  // Lines below the bar's.
  double line_height = 20.0;

  // Lays the legend of `scenario` and `tracks` out for a map of `g`
  // `width` px wide, its text measured by `metrics`.
  static MapLegend Of(const Scenario& scenario,
                      const std::vector<MapTrack>& tracks, const MapGeometry& g,
                      int width, const TextMetrics& metrics);

  // The widest entry, mark and label, in px.
  static double WidestItem(const Scenario& scenario,
                           const std::vector<MapTrack>& tracks,
                           const MapGeometry& g, const TextMetrics& metrics);
};

// The 5 m scale bar and the legend, in the bottom margin of a map of `g`.
void DrawScaleBarAndLegend(Canvas& canvas, const MapGeometry& g,
                           const MapLegend& legend);

}  // namespace povbench
