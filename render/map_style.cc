#include "render/map_style.h"

#include <algorithm>
#include <cmath>

namespace povbench {

namespace {

constexpr double kSmallestText = 13.5;  // px, OpenCV's Hershey at 0.45.
// Text grows with the scale past 20 px/m and with a view wider than 50 em.
constexpr double kTextPerPixelPerMetre = kSmallestText / 20.0;
constexpr double kEmsAcross = 50.0;

}  // namespace

cv::Point2d MapGeometry::Pixel(const Eigen::Vector2d& p) const {
  return {margin + (p.x() - view.min().x()) * pixels_per_metre,
          margin + (view.max().y() - p.y()) * pixels_per_metre};
}

MapGeometry MapGeometryOf(const Scenario& s, const MapStyle& style) {
  MapGeometry g;
  g.view = style.view.value_or(
      Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), s.arena_size));
  g.pixels_per_metre = style.pixels_per_metre;
  const double k = style.pixels_per_metre;
  const Eigen::Vector2d extent = g.view.sizes() * k;
  g.text_size = std::max(
      {kSmallestText, kTextPerPixelPerMetre * k, extent.x() / kEmsAcross});
  g.unit = g.text_size / kSmallestText;
  g.margin = static_cast<int>(std::lround(style.margin * g.unit));
  g.width = static_cast<int>(std::ceil(extent.x())) + 2 * g.margin;
  g.arena_height = static_cast<int>(std::ceil(extent.y())) + 2 * g.margin;
  return g;
}

cv::Point2d MapPixel(const Scenario& s, const MapStyle& style,
                     const Eigen::Vector2d& world) {
  return MapGeometryOf(s, style).Pixel(world);
}

}  // namespace povbench
