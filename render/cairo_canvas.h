#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/canvas.h"

// Cairo's types, kept out of the users' includes.
typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace povbench {

enum class VectorFormat { kSvg, kPdf };

// A canvas that writes an SVG or a PDF file with Cairo: lines, shapes and
// text (as glyph outlines) stay vector, images are embedded as PNG-like
// raster. One pixel is one SVG px or one PDF point; a PDF's page is the
// canvas's size.
class CairoCanvas : public Canvas {
 public:
  CairoCanvas(VectorFormat format, cv::Size size);
  ~CairoCanvas() override;
  CairoCanvas(const CairoCanvas&) = delete;
  CairoCanvas& operator=(const CairoCanvas&) = delete;

  // Ends the drawing and returns the file's bytes (empty after the first
  // call). Throws std::runtime_error when Cairo failed.
  std::string Finish();

  cv::Size size() const override { return size_; }
  double TextWidth(const std::string& text, double size) const override;
  void Polyline(const std::vector<cv::Point2d>& points, bool closed,
                const Stroke& stroke) override;
  void Polygon(const std::vector<cv::Point2d>& points,
               const Rgb& fill) override;
  void Disc(const cv::Point2d& centre, double radius, const Rgb& fill) override;
  void Circle(const cv::Point2d& centre, double radius,
              const Stroke& stroke) override;
  void Text(const cv::Point2d& at, const std::string& text,
            const TextStyle& style) override;
  void Image(const cv::Mat& bgr, const cv::Rect2d& where) override;
  void Clip(const cv::Rect2d& r) override;
  void ResetClip() override;

 private:
  void Path(const std::vector<cv::Point2d>& points, bool closed);
  void SetStroke(const Stroke& stroke);
  void SetColour(const Rgb& colour);
  void SetFont(double size) const;

  cv::Size size_;
  std::string bytes_;  // What Cairo has written so far.
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace povbench
