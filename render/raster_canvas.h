#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/canvas.h"

namespace povbench {

// Text as OpenCV's Hershey simplex font draws it: what a RasterCanvas
// measures, usable before the canvas exists.
class RasterTextMetrics : public TextMetrics {
 public:
  double TextWidth(const std::string& text, double size) const override;
};

// A canvas on a BGR image (CV_8UC3), drawn with OpenCV, antialiased:
// PNG and JPEG files, video frames, the images Python gets.
class RasterCanvas : public Canvas {
 public:
  RasterCanvas(cv::Size size, const Rgb& background);

  const cv::Mat& image() const { return image_; }

  cv::Size size() const override { return image_.size(); }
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
  // The clipped part of the image, and a point on it.
  cv::Mat Target() { return image_(clip_); }
  cv::Point2d OnTarget(const cv::Point2d& p) const {
    return p - cv::Point2d(clip_.tl());
  }
  std::vector<cv::Point> OnTarget(const std::vector<cv::Point2d>& p) const;
  void Dashed(const cv::Point2d& a, const cv::Point2d& b, const Stroke& s);

  cv::Mat image_;
  cv::Rect clip_;  // Within the image.
};

}  // namespace povbench
