#include "render/map_render.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "world/geometry/geometry.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

namespace {

cv::Scalar ClassBgr(uint8_t id, double lighten = 0.0) {
  const auto& rgb = ClassById(id).rgb;
  auto mix = [&](uint8_t c) { return c + (255 - c) * lighten; };
  return cv::Scalar(mix(rgb[2]), mix(rgb[1]), mix(rgb[0]));
}

}  // namespace

cv::Scalar TrackColour(int i) {
  // Okabe-Ito, BGR.
  static const cv::Scalar kPalette[] = {
      {178, 114, 0},    // blue
      {0, 94, 213},     // vermillion
      {115, 158, 0},    // bluish green
      {167, 121, 204},  // reddish purple
      {0, 159, 230},    // orange
      {233, 180, 86},   // sky blue
      {66, 228, 240},   // yellow
  };
  return kPalette[((i % 7) + 7) % 7];
}

cv::Point2d MapPixel(const Scenario& s, const MapStyle& style,
                     const Eigen::Vector2d& p) {
  return {style.margin + p.x() * style.pixels_per_metre,
          style.margin + (s.arena_size.y() - p.y()) * style.pixels_per_metre};
}

cv::Mat RenderMap(const Scenario& s, const Eigen::Vector3d& start,
                  const Eigen::Vector2d& goal,
                  const std::vector<MapTrack>& tracks, const MapStyle& style) {
  const double k = style.pixels_per_metre;
  const int w =
      static_cast<int>(std::ceil(s.arena_size.x() * k)) + 2 * style.margin;
  const int arena_h =
      static_cast<int>(std::ceil(s.arena_size.y() * k)) + 2 * style.margin;
  // The legend follows the 5 m scale bar and wraps onto extra lines below
  // when the arena is too narrow for it (a 20 m wide road, three planners).
  constexpr double kFont = 0.45;
  constexpr int kLine = 20;
  const int legend_x0 = style.margin + static_cast<int>(5 * k) + 50;
  std::vector<cv::Point> legend_at;
  int lx = legend_x0, line = 0;
  for (const MapTrack& t : tracks) {
    int baseline = 0;
    const int width = 40 + cv::getTextSize(t.label, cv::FONT_HERSHEY_SIMPLEX,
                                           kFont, 1, &baseline)
                               .width;
    if (lx > style.margin && lx + width > w) {
      lx = style.margin;
      ++line;
    }
    legend_at.emplace_back(lx, line * kLine);
    lx += width;
  }
  const int h = arena_h + line * kLine;
  cv::Mat map(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const Eigen::Vector2d& p) { return MapPixel(s, style, p); };
  auto poly = [&](const Polygon& polygon) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : polygon) {
      const cv::Point2d q = px(p);
      points.emplace_back(static_cast<int>(std::lround(q.x)),
                          static_cast<int>(std::lround(q.y)));
    }
    return points;
  };
  // Ground and terrain, lightened so obstacles stand out.
  cv::rectangle(map, px({0, s.arena_size.y()}), px({s.arena_size.x(), 0}),
                ClassBgr(s.ground_class, 0.7), cv::FILLED);
  for (const TerrainRegion& r : s.regions) {
    cv::fillPoly(map, std::vector<std::vector<cv::Point>>{poly(r.polygon)},
                 ClassBgr(r.class_id, 0.45), cv::LINE_AA);
  }
  if (s.walls) {
    cv::rectangle(map, px({0, s.arena_size.y()}), px({s.arena_size.x(), 0}),
                  ClassBgr(*FindClassId("wall")), 3);
  }
  for (const Obstacle& o : s.obstacles) {
    const cv::Scalar colour = ClassBgr(o.class_id);
    if (o.is_moving()) {
      std::vector<cv::Point> path;
      for (const Eigen::Vector2d& p : o.motion->waypoints) {
        path.emplace_back(px(p));
      }
      cv::polylines(map, path, o.motion->loop, colour, 1, cv::LINE_AA);
    }
    const Shape& shape = o.shape;
    if (shape.is_circle()) {
      cv::circle(map, px(shape.center()),
                 std::max(1, static_cast<int>(shape.radius() * k)), colour,
                 cv::FILLED, cv::LINE_AA);
    } else {
      cv::fillPoly(map,
                   std::vector<std::vector<cv::Point>>{poly(shape.outline())},
                   colour, cv::LINE_AA);
    }
  }
  // Tracks.
  for (const MapTrack& t : tracks) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector3d& p : t.poses) {
      points.emplace_back(px(p.head<2>()));
    }
    if (points.size() >= 2) {
      cv::polylines(map, points, false, t.colour, 2, cv::LINE_AA);
    }
    if (!t.poses.empty() && style.show_footprint_at_end) {
      const Eigen::Vector3d& e = t.poses.back();
      cv::polylines(map,
                    poly(BoxCorners(e.head<2>(), s.robot.footprint, e.z())),
                    true, t.colour, 1, cv::LINE_AA);
      if (t.failed) {
        const cv::Point2d c = px(e.head<2>());
        const int r = 7;
        cv::line(map, c + cv::Point2d(-r, -r), c + cv::Point2d(r, r), t.colour,
                 2);
        cv::line(map, c + cv::Point2d(-r, r), c + cv::Point2d(r, -r), t.colour,
                 2);
      }
    }
  }
  // Start and goal.
  const cv::Point2d sp = px(start.head<2>());
  cv::circle(map, sp, 7, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  cv::line(map, sp,
           px(start.head<2>() +
              0.8 * Eigen::Vector2d(std::cos(start.z()), std::sin(start.z()))),
           cv::Scalar(0, 160, 0), 2, cv::LINE_AA);
  cv::circle(map, px(goal),
             std::max(3, static_cast<int>(s.episodes.goal_tolerance * k)),
             cv::Scalar(0, 0, 220), 2, cv::LINE_AA);
  cv::circle(map, px(goal), 3, cv::Scalar(0, 0, 220), cv::FILLED, cv::LINE_AA);
  // Scale bar (5 m) and legend.
  const cv::Point bar0(style.margin, arena_h - style.margin / 2);
  const cv::Point bar1(style.margin + static_cast<int>(5 * k),
                       arena_h - style.margin / 2);
  cv::line(map, bar0, bar1, cv::Scalar(0, 0, 0), 2);
  cv::putText(map, "5 m", bar1 + cv::Point(6, 5), cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (size_t i = 0; i < tracks.size(); ++i) {
    const int x = legend_at[i].x;
    const int y = bar0.y + legend_at[i].y;
    cv::line(map, {x, y}, {x + 20, y}, tracks[i].colour, 3);
    cv::putText(map, tracks[i].label, {x + 25, y + 5}, cv::FONT_HERSHEY_SIMPLEX,
                kFont, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return map;
}

}  // namespace povbench
