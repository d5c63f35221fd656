#pragma once

#include <string>
#include <vector>

#include "render/canvas.h"

namespace povbench {

// A part of another canvas: what is drawn at (x, y) lands at `origin` +
// (x, y) on it, so that a map or a panel drawn at its own top left can be
// put anywhere in a figure or a video frame.
class OffsetCanvas : public Canvas {
 public:
  OffsetCanvas(Canvas& base, const cv::Point2d& origin, cv::Size size)
      : base_(base), origin_(origin), size_(size) {}

  cv::Size size() const override { return size_; }
  double TextWidth(const std::string& text, double size) const override {
    return base_.TextWidth(text, size);
  }
  void Polyline(const std::vector<cv::Point2d>& points, bool closed,
                const Stroke& stroke) override {
    base_.Polyline(Moved(points), closed, stroke);
  }
  void Polygon(const std::vector<cv::Point2d>& points,
               const Rgb& fill) override {
    base_.Polygon(Moved(points), fill);
  }
  void Disc(const cv::Point2d& c, double radius, const Rgb& fill) override {
    base_.Disc(c + origin_, radius, fill);
  }
  void Circle(const cv::Point2d& c, double radius,
              const Stroke& stroke) override {
    base_.Circle(c + origin_, radius, stroke);
  }
  void Text(const cv::Point2d& at, const std::string& text,
            const TextStyle& style) override {
    base_.Text(at + origin_, text, style);
  }
  void Image(const cv::Mat& bgr, const cv::Rect2d& where) override {
    base_.Image(bgr, where + origin_);
  }
  void Clip(const cv::Rect2d& r) override { base_.Clip(r + origin_); }
  void ResetClip() override { base_.ResetClip(); }

 private:
  std::vector<cv::Point2d> Moved(const std::vector<cv::Point2d>& points) const {
    std::vector<cv::Point2d> out(points);
    for (cv::Point2d& p : out) {
      p += origin_;
    }
    return out;
  }

  Canvas& base_;
  cv::Point2d origin_;
  cv::Size size_;
};

}  // namespace povbench
