#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/palette.h"

namespace povbench {

// How a line is drawn: its colour, its width in canvas pixels, and dashes
// `dash` pixels long with gaps as long (0: solid).
struct Stroke {
  Rgb colour;
  double width = 1.0;
  double dash = 0.0;
};

// How text is drawn: `size` is the font's em in canvas pixels; a halo is
// an outline of that colour around the glyphs, for text over pictures.
struct TextStyle {
  double size = 13.0;
  Rgb colour;
  std::optional<Rgb> halo;
};

// Text measured as a canvas of one kind draws it, so that layouts made
// before the canvas exists (legends that wrap) match what it draws.
class TextMetrics {
 public:
  virtual ~TextMetrics() = default;
  // The advance width of `text`, in pixels, at font size `size`.
  virtual double TextWidth(const std::string& text, double size) const = 0;
};

// What the pictures of povbench are drawn with: one interface, a raster
// backend (OpenCV, for PNG and JPEG, render/raster_canvas.h) and a vector
// one (Cairo, for SVG and PDF, render/cairo_canvas.h), so that a map or a
// planning panel is drawn once for every format. Coordinates are pixels,
// x right and y down from the top left; one pixel is one point in a PDF.
class Canvas : public TextMetrics {
 public:
  virtual cv::Size size() const = 0;

  virtual void Polyline(const std::vector<cv::Point2d>& points, bool closed,
                        const Stroke& stroke) = 0;
  // A filled simple polygon.
  virtual void Polygon(const std::vector<cv::Point2d>& points,
                       const Rgb& fill) = 0;
  virtual void Disc(const cv::Point2d& centre, double radius,
                    const Rgb& fill) = 0;
  virtual void Circle(const cv::Point2d& centre, double radius,
                      const Stroke& stroke) = 0;
  // `text` with its baseline's left end at `at`.
  virtual void Text(const cv::Point2d& at, const std::string& text,
                    const TextStyle& style) = 0;
  // A BGR image (CV_8UC3) scaled into `where`: raster even in a vector
  // file (camera views).
  virtual void Image(const cv::Mat& bgr, const cv::Rect2d& where) = 0;
  // Drawing after this shows only inside `r`, until ResetClip.
  virtual void Clip(const cv::Rect2d& r) = 0;
  virtual void ResetClip() = 0;

  void Line(const cv::Point2d& a, const cv::Point2d& b, const Stroke& stroke) {
    Polyline({a, b}, false, stroke);
  }
  void FillRect(const cv::Rect2d& r, const Rgb& fill) {
    Polygon(Corners(r), fill);
  }
  void StrokeRect(const cv::Rect2d& r, const Stroke& stroke) {
    Polyline(Corners(r), true, stroke);
  }

 private:
  static std::vector<cv::Point2d> Corners(const cv::Rect2d& r) {
    return {r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}};
  }
};

}  // namespace povbench
