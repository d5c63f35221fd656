#include "render/laser_render.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace povbench {

cv::Mat DrawLaserScan(const LaserScan& scan, double radius,
                      double pixels_per_metre) {
  const int side =
      static_cast<int>(std::lround(2.0 * radius * pixels_per_metre));
  cv::Mat image(side, side, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Point2d centre(0.5 * side, 0.5 * side);
  // Body (x forward, y left) to image (up, left).
  auto pixel = [&](double x, double y) {
    return cv::Point(
        static_cast<int>(std::lround(centre.x - y * pixels_per_metre)),
        static_cast<int>(std::lround(centre.y - x * pixels_per_metre)));
  };
  const cv::Point sensor = pixel(scan.spec.mount_forward, 0.0);
  for (size_t k = 0; k < scan.ranges.size(); ++k) {
    const double r = scan.ranges[k];
    if (std::isnan(r)) {
      continue;
    }
    const double a = scan.spec.angle(static_cast<int>(k));
    const double reach = std::isfinite(r) ? std::min(r, radius) : radius;
    const cv::Point end = pixel(scan.spec.mount_forward + reach * std::cos(a),
                                reach * std::sin(a));
    cv::line(image, sensor, end, cv::Scalar(235, 225, 215), 1);
    if (std::isfinite(r) && r <= radius) {
      cv::circle(image, end, 2, cv::Scalar(30, 30, 200), cv::FILLED);
    }
  }
  // The Jackal-sized body, for scale.
  const double half_l = 0.254, half_w = 0.215;
  cv::rectangle(image, pixel(half_l, half_w), pixel(-half_l, -half_w),
                cv::Scalar(60, 140, 60), 2);
  return image;
}

}  // namespace povbench
