#include "render/raster_canvas.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace povbench {

namespace {

// Hershey simplex's capitals are 22 px high at scale 1; a sans-serif
// font's are 0.73 em: so that a size means about the same text in PNG and
// in SVG or PDF.
constexpr double kEmPerHersheyScale = 30.0;

double HersheyScale(double size) {
  return size / kEmPerHersheyScale;
}

// Strokes of text thicken with its size, so that large text is not a
// hairline.
int TextThickness(double size) {
  return std::max(1, static_cast<int>(std::lround(size / 18.0)));
}

int Thickness(double width) {
  return std::max(1, static_cast<int>(std::lround(width)));
}

cv::Scalar Bgr(const Rgb& c) {
  return cv::Scalar(c.b, c.g, c.r);
}

}  // namespace

double RasterTextMetrics::TextWidth(const std::string& text,
                                    double size) const {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, HersheyScale(size),
                         TextThickness(size), &baseline)
      .width;
}

RasterCanvas::RasterCanvas(cv::Size size, const Rgb& background)
    : image_(size, CV_8UC3, Bgr(background)), clip_(cv::Point(), size) {}

void RasterCanvas::Clip(const cv::Rect2d& r) {
  clip_ = cv::Rect(cv::Point(r.tl()), cv::Point(r.br())) &
          cv::Rect(cv::Point(), image_.size());
}

void RasterCanvas::ResetClip() {
  clip_ = cv::Rect(cv::Point(), image_.size());
}

std::vector<cv::Point> RasterCanvas::OnTarget(
    const std::vector<cv::Point2d>& points) const {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const cv::Point2d& p : points) {
    out.emplace_back(OnTarget(p));  // cv::Point from Point2d rounds.
  }
  return out;
}

double RasterCanvas::TextWidth(const std::string& text, double size) const {
  return RasterTextMetrics().TextWidth(text, size);
}

void RasterCanvas::Polyline(const std::vector<cv::Point2d>& points, bool closed,
                            const Stroke& stroke) {
  if (points.size() < 2) {
    return;
  }
  if (stroke.dash > 0.0) {
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      Dashed(points[i], points[i + 1], stroke);
    }
    if (closed) {
      Dashed(points.back(), points.front(), stroke);
    }
    return;
  }
  cv::Mat target = Target();
  cv::polylines(target, OnTarget(points), closed, Bgr(stroke.colour),
                Thickness(stroke.width), cv::LINE_AA);
}

// Dashes `dash` px long with gaps as long, from a to b.
void RasterCanvas::Dashed(const cv::Point2d& a, const cv::Point2d& b,
                          const Stroke& s) {
  const int pieces = std::max(1, static_cast<int>(cv::norm(b - a) / s.dash));
  for (int i = 0; i < pieces; i += 2) {
    const cv::Point2d p = a + (b - a) * (static_cast<double>(i) / pieces);
    const cv::Point2d q =
        a + (b - a) * (std::min(i + 1, pieces) / static_cast<double>(pieces));
    cv::Mat target = Target();
    cv::line(target, OnTarget(p), OnTarget(q), Bgr(s.colour),
             Thickness(s.width), cv::LINE_AA);
  }
}

void RasterCanvas::Polygon(const std::vector<cv::Point2d>& points,
                           const Rgb& fill) {
  if (points.size() < 3) {
    return;
  }
  cv::Mat target = Target();
  cv::fillPoly(target, std::vector<std::vector<cv::Point>>{OnTarget(points)},
               Bgr(fill), cv::LINE_AA);
}

void RasterCanvas::Disc(const cv::Point2d& centre, double radius,
                        const Rgb& fill) {
  cv::Mat target = Target();
  cv::circle(target, OnTarget(centre), std::max(1, static_cast<int>(radius)),
             Bgr(fill), cv::FILLED, cv::LINE_AA);
}

void RasterCanvas::Circle(const cv::Point2d& centre, double radius,
                          const Stroke& stroke) {
  cv::Mat target = Target();
  cv::circle(target, OnTarget(centre), std::max(1, static_cast<int>(radius)),
             Bgr(stroke.colour), Thickness(stroke.width), cv::LINE_AA);
}

void RasterCanvas::Text(const cv::Point2d& at, const std::string& text,
                        const TextStyle& style) {
  const double scale = HersheyScale(style.size);
  const int thickness = TextThickness(style.size);
  cv::Mat target = Target();
  if (style.halo) {
    cv::putText(target, text, OnTarget(at), cv::FONT_HERSHEY_SIMPLEX, scale,
                Bgr(*style.halo), thickness + 2, cv::LINE_AA);
  }
  cv::putText(target, text, OnTarget(at), cv::FONT_HERSHEY_SIMPLEX, scale,
              Bgr(style.colour), thickness, cv::LINE_AA);
}

void RasterCanvas::Image(const cv::Mat& bgr, const cv::Rect2d& where) {
  const cv::Rect to(cv::Point(where.tl()), cv::Point(where.br()));
  const cv::Rect visible = to & clip_;
  if (bgr.empty() || visible.empty()) {
    return;
  }
  cv::Mat scaled = bgr;
  if (bgr.size() != to.size()) {
    const bool shrinking = to.width < bgr.cols;
    cv::resize(bgr, scaled, to.size(), 0, 0,
               shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  scaled(visible - to.tl()).copyTo(image_(visible));
}

}  // namespace povbench
