#include "render/map_render.h"

#include <algorithm>
#include <cmath>

#include "common/palette.h"
#include "common/scenario_geometry.h"
#include "render/raster_canvas.h"
#include "world/geometry/geometry.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

namespace {

// px at the smallest map (MapGeometry::unit 1).
constexpr double kStartRadius = 7.0;
constexpr double kTrackWidth = 2.0;
constexpr double kCross = 7.0;        // Half the failed end's cross.
constexpr double kHeadingTick = 0.8;  // m
constexpr double kTitleSize = 15.0;

Rgb ClassColour(const ClassSet& classes, uint8_t id, double lighten = 0.0) {
  const auto rgb = classes.Rgb(id);
  auto mix = [&](uint8_t c) {
    // As OpenCV rounds a cv::Scalar (half to even), so PNGs stay as they were.
    return static_cast<uint8_t>(cvRound(c + (255 - c) * lighten));
  };
  return {mix(rgb[0]), mix(rgb[1]), mix(rgb[2])};
}

Eigen::AlignedBox2d Bounds(const ShapeDrawing& drawing) {
  Eigen::AlignedBox2d box;
  for (const Disc& d : drawing.discs) {
    box.extend(d.center - Eigen::Vector2d::Constant(d.radius));
    box.extend(d.center + Eigen::Vector2d::Constant(d.radius));
  }
  for (const PointList& polygon : drawing.polygons) {
    for (const Eigen::Vector2d& p : polygon) {
      box.extend(p);
    }
  }
  return box;
}

}  // namespace

Rgb TrackColour(int i) {
  const int n = static_cast<int>(kTrackPalette.size());
  return kTrackPalette[((i % n) + n) % n];
}

MapFigure::MapFigure(const Scenario& s, const Eigen::Vector3d& start,
                     const Eigen::Vector2d& goal, std::vector<MapTrack> tracks,
                     const MapStyle& style, const TextMetrics& metrics)
    : scenario_(s),
      start_(start),
      goal_(goal),
      tracks_(std::move(tracks)),
      style_(style),
      geometry_(MapGeometryOf(s, style)),
      width_(Width(s, tracks_, style, geometry_, metrics)),
      legend_(MapLegend::Of(s, tracks_, geometry_, width_, metrics)) {}

int MapFigure::Width(const Scenario& s, const std::vector<MapTrack>& tracks,
                     const MapStyle& style, const MapGeometry& g,
                     const TextMetrics& metrics) {
  const double title = metrics.TextWidth(style.title, kTitleSize * g.unit);
  const double item = MapLegend::WidestItem(s, tracks, g, metrics);
  return std::max(g.width, static_cast<int>(std::ceil(std::max(title, item) +
                                                      2.0 * g.margin)));
}

cv::Size MapFigure::size() const {
  return {width_, geometry_.arena_height +
                      static_cast<int>(std::lround(legend_.extra_lines *
                                                   legend_.line_height))};
}

std::vector<cv::Point2d> MapFigure::Pixels(
    const std::vector<Eigen::Vector2d>& world) const {
  std::vector<cv::Point2d> out;
  out.reserve(world.size());
  for (const Eigen::Vector2d& p : world) {
    out.push_back(geometry_.Pixel(p));
  }
  return out;
}

// Whether any of a shape shows: what does not stays out of the file.
bool MapFigure::InView(const ShapeDrawing& drawing) const {
  return Bounds(drawing).intersects(geometry_.view);
}

void MapFigure::DrawTerrain(Canvas& canvas) const {
  const Scenario& s = scenario_;
  const cv::Rect2d arena(geometry_.Pixel({0, s.arena_size.y()}),
                         geometry_.Pixel({s.arena_size.x(), 0}));
  // Ground and terrain, lightened so obstacles stand out.
  canvas.FillRect(arena, ClassColour(s.classes, s.ground_class, 0.7));
  for (const TerrainRegion& r : s.regions) {
    if (InView({{}, {r.polygon}})) {
      canvas.Polygon(Pixels(r.polygon),
                     ClassColour(s.classes, r.class_id, 0.45));
    }
  }
  if (s.walls) {
    canvas.StrokeRect(arena, {ClassColour(s.classes, *FindClassId("wall")),
                              3.0 * geometry_.unit});
  }
}

// Where a moving obstacle goes: from its start to the first waypoint, then
// round (loop) or back and forth along the waypoints, dashed, with a dot
// at every waypoint.
void MapFigure::DrawMovingPath(Canvas& canvas, const Obstacle& o) const {
  const double u = geometry_.unit;
  std::vector<Eigen::Vector2d> path = {o.shape.center()};
  path.insert(path.end(), o.motion->waypoints.begin(),
              o.motion->waypoints.end());
  if (o.motion->loop && o.motion->waypoints.size() > 2) {
    path.push_back(path[1]);
  }
  const std::vector<cv::Point2d> pixels = Pixels(path);
  canvas.Polyline(pixels, false, {kMovingPathColour, 2.0 * u, 6.0 * u});
  for (size_t i = 1; i < pixels.size(); ++i) {
    canvas.Disc(pixels[i], 3.0 * u, kMovingPathColour);
  }
}

// Every obstacle from its drawing (Shape::Geometry), as every reader of
// reports draws it: discs exactly, polygons filled.
void MapFigure::DrawObstacles(Canvas& canvas) const {
  const Scenario& s = scenario_;
  for (const Obstacle& o : s.obstacles) {
    if (o.is_moving()) {
      DrawMovingPath(canvas, o);
    }
    const ShapeDrawing drawing = o.shape.Geometry().draw;
    if (!InView(drawing)) {
      continue;
    }
    const Rgb colour = ClassColour(s.classes, o.class_id);
    for (const Disc& d : drawing.discs) {
      canvas.Disc(geometry_.Pixel(d.center),
                  std::max(1.0, d.radius * geometry_.pixels_per_metre), colour);
    }
    for (const PointList& p : drawing.polygons) {
      canvas.Polygon(Pixels(p), colour);
    }
  }
}

void MapFigure::DrawTrackEnd(Canvas& canvas, const MapTrack& t) const {
  const double u = geometry_.unit;
  const Eigen::Vector3d& e = t.poses.back();
  canvas.Polyline(
      Pixels(BoxCorners(e.head<2>(), scenario_.robot.footprint, e.z())), true,
      {t.colour, u});
  if (t.failed) {
    const cv::Point2d c = geometry_.Pixel(e.head<2>());
    const double r = kCross * u;
    canvas.Line(c + cv::Point2d(-r, -r), c + cv::Point2d(r, r),
                {t.colour, 2.0 * u});
    canvas.Line(c + cv::Point2d(-r, r), c + cv::Point2d(r, -r),
                {t.colour, 2.0 * u});
  }
}

void MapFigure::DrawTracks(Canvas& canvas) const {
  for (const MapTrack& t : tracks_) {
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Vector3d& p : t.poses) {
      points.push_back(p.head<2>());
    }
    canvas.Polyline(Pixels(points), false,
                    {t.colour, kTrackWidth * geometry_.unit});
    if (!t.poses.empty() && style_.show_footprint_at_end) {
      DrawTrackEnd(canvas, t);
    }
  }
}

void MapFigure::DrawStartAndGoal(Canvas& canvas) const {
  const double u = geometry_.unit;
  const cv::Point2d sp = geometry_.Pixel(start_.head<2>());
  canvas.Disc(sp, kStartRadius * u, kStartColour);
  const Eigen::Vector2d heading(std::cos(start_.z()), std::sin(start_.z()));
  canvas.Line(sp, geometry_.Pixel(start_.head<2>() + kHeadingTick * heading),
              {kStartColour, 2.0 * u});
  const cv::Point2d gp = geometry_.Pixel(goal_);
  canvas.Circle(gp,
                std::max(3.0, scenario_.episodes.goal_tolerance *
                                  geometry_.pixels_per_metre),
                {kGoalColour, 2.0 * u});
  canvas.Disc(gp, 3.0 * u, kGoalColour);
}

void MapFigure::Draw(Canvas& canvas) const {
  const MapGeometry& g = geometry_;
  if (style_.view) {
    // A part of the arena stays inside its box; the margins hold the
    // title, the scale bar and the legend.
    canvas.Clip(cv::Rect2d(g.Pixel({g.view.min().x(), g.view.max().y()}),
                           g.Pixel({g.view.max().x(), g.view.min().y()})));
  }
  DrawTerrain(canvas);
  DrawObstacles(canvas);
  DrawTracks(canvas);
  DrawStartAndGoal(canvas);
  canvas.ResetClip();
  DrawScaleBarAndLegend(canvas, g, legend_);
  if (!style_.title.empty()) {
    canvas.Text({static_cast<double>(g.margin), g.margin - 10.0 * g.unit},
                style_.title, {kTitleSize * g.unit, {0, 0, 0}});
  }
}

double MapScaleToFit(const Scenario& s, const std::vector<MapTrack>& tracks,
                     MapStyle style, const TextMetrics& metrics, cv::Size box) {
  const auto size_at = [&](double k) {
    style.pixels_per_metre = k;
    return MapFigure(s, {0, 0, 0}, {0, 0}, tracks, style, metrics).size();
  };
  // Margins and text grow with the scale, so the ratio is approached a few
  // times, then the scale lowered until the map fits.
  double k = style.pixels_per_metre;
  for (int i = 0; i < 4; ++i) {
    const cv::Size at = size_at(k);
    k *= std::min(static_cast<double>(box.width) / at.width,
                  static_cast<double>(box.height) / at.height);
  }
  while (k > 1.0 &&
         (size_at(k).width > box.width || size_at(k).height > box.height)) {
    k *= 0.98;
  }
  return k;
}

cv::Mat RenderMap(const Scenario& s, const Eigen::Vector3d& start,
                  const Eigen::Vector2d& goal,
                  const std::vector<MapTrack>& tracks, const MapStyle& style) {
  const MapFigure figure(s, start, goal, tracks, style, RasterTextMetrics());
  RasterCanvas canvas(figure.size(), {255, 255, 255});
  figure.Draw(canvas);
  return canvas.image();
}

}  // namespace povbench
