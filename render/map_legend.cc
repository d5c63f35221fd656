#include "render/map_legend.h"

#include <algorithm>

namespace povbench {

namespace {

// px at the smallest map (MapGeometry::unit 1).
constexpr double kLineHeight = 20.0;
constexpr double kMarkWidth = 25.0;  // Mark and the gap before its label.
constexpr double kItemGap = 15.0;    // After a label.
constexpr double kStartRadius = 6.0;
constexpr double kGoalRadius = 7.0;

const char* const kScaleBarLabel = "5 m";

std::vector<LegendItem> Items(const Scenario& s,
                              const std::vector<MapTrack>& tracks) {
  std::vector<LegendItem> items = {
      {LegendItem::Mark::kStart, "start", kStartColour},
      {LegendItem::Mark::kGoal, "goal (success radius)", kGoalColour}};
  for (const Obstacle& o : s.obstacles) {
    if (o.is_moving()) {
      items.push_back({LegendItem::Mark::kDashed, "moving obstacle path",
                       kMovingPathColour});
      break;
    }
  }
  for (const MapTrack& t : tracks) {
    items.push_back({LegendItem::Mark::kTrack, t.label, t.colour});
  }
  return items;
}

cv::Point2d BarLeft(const MapGeometry& g) {
  return {static_cast<double>(g.margin), g.arena_height - g.margin / 2.0};
}

cv::Point2d BarRight(const MapGeometry& g) {
  return BarLeft(g) + cv::Point2d(5.0 * g.pixels_per_metre, 0.0);
}

void DrawMark(Canvas& canvas, const LegendItem& item, const cv::Point2d& at,
              double u) {
  const cv::Point2d mid = at + cv::Point2d(10.0 * u, 0.0);
  switch (item.mark) {
    case LegendItem::Mark::kStart:
      canvas.Disc(mid, kStartRadius * u, item.colour);
      break;
    case LegendItem::Mark::kGoal:
      canvas.Circle(mid, kGoalRadius * u, {item.colour, 2.0 * u});
      canvas.Disc(mid, 2.0 * u, item.colour);
      break;
    case LegendItem::Mark::kDashed:
      canvas.Line(at, at + cv::Point2d(20.0 * u, 0.0),
                  {item.colour, 2.0 * u, 5.0 * u});
      break;
    case LegendItem::Mark::kTrack:
      canvas.Line(at, at + cv::Point2d(20.0 * u, 0.0), {item.colour, 3.0 * u});
      break;
  }
}

}  // namespace

double MapLegend::WidestItem(const Scenario& s,
                             const std::vector<MapTrack>& tracks,
                             const MapGeometry& g, const TextMetrics& metrics) {
  double widest = 0.0;
  for (const LegendItem& item : Items(s, tracks)) {
    widest = std::max(widest, kMarkWidth * g.unit +
                                  metrics.TextWidth(item.label, g.text_size));
  }
  return widest;
}

MapLegend MapLegend::Of(const Scenario& s, const std::vector<MapTrack>& tracks,
                        const MapGeometry& g, int width,
                        const TextMetrics& metrics) {
  const double u = g.unit;
  MapLegend legend;
  legend.items = Items(s, tracks);
  legend.line_height = kLineHeight * u;
  // 50 px after the bar, room for its label, as the maps always had it.
  const double first_x = BarRight(g).x + 50.0 * u;
  double x = first_x;
  int line = 0;
  for (const LegendItem& item : legend.items) {
    const double item_width = (kMarkWidth + kItemGap) * u +
                              metrics.TextWidth(item.label, g.text_size);
    if (x > g.margin && x + item_width > width) {
      x = g.margin;
      ++line;
    }
    legend.at.emplace_back(x, line * legend.line_height);
    x += item_width;
  }
  legend.extra_lines = line;
  return legend;
}

void DrawScaleBarAndLegend(Canvas& canvas, const MapGeometry& g,
                           const MapLegend& legend) {
  const double u = g.unit;
  const Rgb black{0, 0, 0};
  const TextStyle text{g.text_size, black};
  // Text baselines sit a third of the text below the marks' middle.
  const cv::Point2d baseline(0.0, 0.37 * g.text_size);
  canvas.Line(BarLeft(g), BarRight(g), {black, 2.0 * u});
  canvas.Text(BarRight(g) + cv::Point2d(6.0 * u, 0.0) + baseline,
              kScaleBarLabel, text);
  for (size_t i = 0; i < legend.items.size(); ++i) {
    const cv::Point2d at(legend.at[i].x, BarLeft(g).y + legend.at[i].y);
    DrawMark(canvas, legend.items[i], at, u);
    canvas.Text(at + cv::Point2d(kMarkWidth * u, 0.0) + baseline,
                legend.items[i].label, text);
  }
}

}  // namespace povbench
