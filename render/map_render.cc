#include "render/map_render.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/palette.h"
#include "common/scenario_geometry.h"
#include "world/geometry/geometry.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

namespace {

cv::Scalar ClassBgr(const ClassSet& classes, uint8_t id, double lighten = 0.0) {
  const auto rgb = classes.Rgb(id);
  auto mix = [&](uint8_t c) { return c + (255 - c) * lighten; };
  return cv::Scalar(mix(rgb[2]), mix(rgb[1]), mix(rgb[0]));
}

cv::Scalar Bgr(const Rgb& c) {
  return cv::Scalar(c.b, c.g, c.r);
}

}  // namespace

cv::Scalar TrackColour(int i) {
  const int n = static_cast<int>(kTrackPalette.size());
  return Bgr(kTrackPalette[((i % n) + n) % n]);
}

cv::Point2d MapPixel(const Scenario& s, const MapStyle& style,
                     const Eigen::Vector2d& p) {
  return {style.margin + p.x() * style.pixels_per_metre,
          style.margin + (s.arena_size.y() - p.y()) * style.pixels_per_metre};
}

namespace {

constexpr double kLegendFont = 0.45;
constexpr int kLegendLine = 20;

constexpr int kStartRadius = 7;
const cv::Scalar kStartBgr = Bgr(kStartColour);
const cv::Scalar kGoalBgr = Bgr(kGoalColour);
const cv::Scalar kMovingPathBgr = Bgr(kMovingPathColour);

// A legend entry: the start, the goal, moving obstacles' paths, a track.
struct LegendItem {
  enum class Mark { kStart, kGoal, kDashed, kTrack };
  Mark mark = Mark::kTrack;
  std::string label;
  cv::Scalar colour;
};

std::vector<LegendItem> LegendItems(const Scenario& s,
                                    const std::vector<MapTrack>& tracks) {
  std::vector<LegendItem> items = {
      {LegendItem::Mark::kStart, "start", kStartBgr},
      {LegendItem::Mark::kGoal, "goal (success radius)", kGoalBgr}};
  for (const Obstacle& o : s.obstacles) {
    if (o.is_moving()) {
      items.push_back(
          {LegendItem::Mark::kDashed, "moving obstacle path", kMovingPathBgr});
      break;
    }
  }
  for (const MapTrack& t : tracks) {
    items.push_back({LegendItem::Mark::kTrack, t.label, t.colour});
  }
  return items;
}

// Where each legend entry goes: x in the image, y relative to the
// scale bar; `lines` is how many lines were added below the first.
struct LegendLayout {
  std::vector<cv::Point> at;
  int lines = 0;
};

// The legend follows the 5 m scale bar and wraps onto extra lines below
// when the arena is too narrow for it (a 20 m wide road, three planners).
LegendLayout LayOutLegend(const std::vector<LegendItem>& items,
                          const MapStyle& style, int w) {
  const double k = style.pixels_per_metre;
  const int legend_x0 = style.margin + static_cast<int>(5 * k) + 50;
  LegendLayout legend;
  int lx = legend_x0, line = 0;
  for (const LegendItem& t : items) {
    int baseline = 0;
    const int width = 40 + cv::getTextSize(t.label, cv::FONT_HERSHEY_SIMPLEX,
                                           kLegendFont, 1, &baseline)
                               .width;
    if (lx > style.margin && lx + width > w) {
      lx = style.margin;
      ++line;
    }
    legend.at.emplace_back(lx, line * kLegendLine);
    lx += width;
  }
  legend.lines = line;
  return legend;
}

std::vector<cv::Point> PolygonPixels(const Scenario& s, const MapStyle& style,
                                     const Polygon& polygon) {
  std::vector<cv::Point> points;
  for (const Eigen::Vector2d& p : polygon) {
    const cv::Point2d q = MapPixel(s, style, p);
    points.emplace_back(static_cast<int>(std::lround(q.x)),
                        static_cast<int>(std::lround(q.y)));
  }
  return points;
}

void DrawTerrain(cv::Mat& map, const Scenario& s, const MapStyle& style) {
  const cv::Point2d top_left = MapPixel(s, style, {0, s.arena_size.y()});
  const cv::Point2d bottom_right = MapPixel(s, style, {s.arena_size.x(), 0});
  // Ground and terrain, lightened so obstacles stand out.
  cv::rectangle(map, top_left, bottom_right,
                ClassBgr(s.classes, s.ground_class, 0.7), cv::FILLED);
  for (const TerrainRegion& r : s.regions) {
    cv::fillPoly(
        map,
        std::vector<std::vector<cv::Point>>{PolygonPixels(s, style, r.polygon)},
        ClassBgr(s.classes, r.class_id, 0.45), cv::LINE_AA);
  }
  if (s.walls) {
    cv::rectangle(map, top_left, bottom_right,
                  ClassBgr(s.classes, *FindClassId("wall")), 3);
  }
}

// A dashed line from a to b (pixels), dashes `dash` px long.
void DashedLine(cv::Mat& map, cv::Point2d a, cv::Point2d b,
                const cv::Scalar& colour, double dash = 6.0) {
  const double length = cv::norm(b - a);
  const int pieces = std::max(1, static_cast<int>(length / dash));
  for (int i = 0; i < pieces; i += 2) {
    const cv::Point2d p = a + (b - a) * (static_cast<double>(i) / pieces);
    const cv::Point2d q =
        a + (b - a) * (std::min(i + 1.0, static_cast<double>(pieces)) / pieces);
    cv::line(map, p, q, colour, 2, cv::LINE_AA);
  }
}

// Where a moving obstacle goes: from its start to the first waypoint, then
// round (loop) or back and forth along the waypoints, dashed, with an
// arrow-like dot at every waypoint.
void DrawMovingPath(cv::Mat& map, const Scenario& s, const MapStyle& style,
                    const Obstacle& o) {
  std::vector<cv::Point2d> path = {MapPixel(s, style, o.shape.center())};
  for (const Eigen::Vector2d& p : o.motion->waypoints) {
    path.push_back(MapPixel(s, style, p));
  }
  if (o.motion->loop && o.motion->waypoints.size() > 2) {
    path.push_back(path[1]);
  }
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    DashedLine(map, path[i], path[i + 1], kMovingPathBgr);
  }
  for (size_t i = 1; i < path.size(); ++i) {
    cv::circle(map, path[i], 3, kMovingPathBgr, cv::FILLED, cv::LINE_AA);
  }
}

// A shape from its drawing (Shape::Geometry), as every reader of reports
// draws it: discs exactly, polygons filled.
void DrawShape(cv::Mat& map, const Scenario& s, const MapStyle& style,
               const ShapeDrawing& drawing, const cv::Scalar& colour) {
  for (const Disc& d : drawing.discs) {
    cv::circle(map, MapPixel(s, style, d.center),
               std::max(1, static_cast<int>(d.radius * style.pixels_per_metre)),
               colour, cv::FILLED, cv::LINE_AA);
  }
  for (const PointList& p : drawing.polygons) {
    cv::fillPoly(
        map, std::vector<std::vector<cv::Point>>{PolygonPixels(s, style, p)},
        colour, cv::LINE_AA);
  }
}

void DrawObstacles(cv::Mat& map, const Scenario& s, const MapStyle& style) {
  for (const Obstacle& o : s.obstacles) {
    const cv::Scalar colour = ClassBgr(s.classes, o.class_id);
    if (o.is_moving()) {
      DrawMovingPath(map, s, style, o);
    }
    DrawShape(map, s, style, o.shape.Geometry().draw, colour);
  }
}

void DrawTracks(cv::Mat& map, const Scenario& s, const MapStyle& style,
                const std::vector<MapTrack>& tracks) {
  for (const MapTrack& t : tracks) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector3d& p : t.poses) {
      points.emplace_back(MapPixel(s, style, p.head<2>()));
    }
    if (points.size() >= 2) {
      cv::polylines(map, points, false, t.colour, 2, cv::LINE_AA);
    }
    if (!t.poses.empty() && style.show_footprint_at_end) {
      const Eigen::Vector3d& e = t.poses.back();
      cv::polylines(
          map,
          PolygonPixels(s, style,
                        BoxCorners(e.head<2>(), s.robot.footprint, e.z())),
          true, t.colour, 1, cv::LINE_AA);
      if (t.failed) {
        const cv::Point2d c = MapPixel(s, style, e.head<2>());
        const int r = 7;
        cv::line(map, c + cv::Point2d(-r, -r), c + cv::Point2d(r, r), t.colour,
                 2);
        cv::line(map, c + cv::Point2d(-r, r), c + cv::Point2d(r, -r), t.colour,
                 2);
      }
    }
  }
}

void DrawStartAndGoal(cv::Mat& map, const Scenario& s, const MapStyle& style,
                      const Eigen::Vector3d& start,
                      const Eigen::Vector2d& goal) {
  const cv::Point2d sp = MapPixel(s, style, start.head<2>());
  cv::circle(map, sp, kStartRadius, kStartBgr, cv::FILLED, cv::LINE_AA);
  cv::line(
      map, sp,
      MapPixel(s, style,
               start.head<2>() + 0.8 * Eigen::Vector2d(std::cos(start.z()),
                                                       std::sin(start.z()))),
      kStartBgr, 2, cv::LINE_AA);
  const cv::Point2d gp = MapPixel(s, style, goal);
  cv::circle(map, gp,
             std::max(3, static_cast<int>(s.episodes.goal_tolerance *
                                          style.pixels_per_metre)),
             kGoalBgr, 2, cv::LINE_AA);
  cv::circle(map, gp, 3, kGoalBgr, cv::FILLED, cv::LINE_AA);
}

// The 5 m scale bar sits in the bottom margin of the arena; the legend's
// first line continues it and further lines go below.
void DrawScaleBarAndLegend(cv::Mat& map, const MapStyle& style, int arena_h,
                           const std::vector<LegendItem>& items,
                           const LegendLayout& legend) {
  const cv::Point bar0(style.margin, arena_h - style.margin / 2);
  const cv::Point bar1(
      style.margin + static_cast<int>(5 * style.pixels_per_metre),
      arena_h - style.margin / 2);
  cv::line(map, bar0, bar1, cv::Scalar(0, 0, 0), 2);
  cv::putText(map, "5 m", bar1 + cv::Point(6, 5), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (size_t i = 0; i < items.size(); ++i) {
    const int x = legend.at[i].x;
    const int y = bar0.y + legend.at[i].y;
    const LegendItem& item = items[i];
    switch (item.mark) {
      case LegendItem::Mark::kStart:
        cv::circle(map, {x + 10, y}, kStartRadius - 1, item.colour, cv::FILLED,
                   cv::LINE_AA);
        break;
      case LegendItem::Mark::kGoal:
        cv::circle(map, {x + 10, y}, 7, item.colour, 2, cv::LINE_AA);
        cv::circle(map, {x + 10, y}, 2, item.colour, cv::FILLED, cv::LINE_AA);
        break;
      case LegendItem::Mark::kDashed:
        DashedLine(map, cv::Point2d(x, y), cv::Point2d(x + 20, y), item.colour,
                   5.0);
        break;
      case LegendItem::Mark::kTrack:
        cv::line(map, {x, y}, {x + 20, y}, item.colour, 3);
        break;
    }
    cv::putText(map, item.label, {x + 25, y + 5}, cv::FONT_HERSHEY_SIMPLEX,
                kLegendFont, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat RenderMap(const Scenario& s, const Eigen::Vector3d& start,
                  const Eigen::Vector2d& goal,
                  const std::vector<MapTrack>& tracks, const MapStyle& style) {
  const double k = style.pixels_per_metre;
  const int w =
      static_cast<int>(std::ceil(s.arena_size.x() * k)) + 2 * style.margin;
  const int arena_h =
      static_cast<int>(std::ceil(s.arena_size.y() * k)) + 2 * style.margin;
  const std::vector<LegendItem> items = LegendItems(s, tracks);
  const LegendLayout legend = LayOutLegend(items, style, w);
  const int h = arena_h + legend.lines * kLegendLine;
  cv::Mat map(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  DrawTerrain(map, s, style);
  DrawObstacles(map, s, style);
  DrawTracks(map, s, style, tracks);
  DrawStartAndGoal(map, s, style, start, goal);
  DrawScaleBarAndLegend(map, style, arena_h, items, legend);
  if (!style.title.empty()) {
    cv::putText(map, style.title, {style.margin, style.margin - 10},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  return map;
}

}  // namespace povbench
