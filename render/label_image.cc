#include "render/label_image.h"

#include <array>

#include <opencv2/imgproc.hpp>

#include "world/scenario/semantic_classes.h"

namespace povbench {

cv::Mat ColorizeLabels(const cv::Mat& labels, const ClassSet& classes) {
  cv::Mat lut(1, 256, CV_8UC3);
  for (int i = 0; i < 256; ++i) {
    const auto rgb = classes.Rgb(static_cast<uint8_t>(i));
    lut.at<cv::Vec3b>(i) = cv::Vec3b(rgb[2], rgb[1], rgb[0]);
  }
  cv::Mat labels3;
  cv::cvtColor(labels, labels3, cv::COLOR_GRAY2BGR);
  cv::Mat colour;
  cv::LUT(labels3, lut, colour);
  return colour;
}

cv::Mat WithClassLegend(const cv::Mat& colour, const cv::Mat& labels,
                        const ClassSet& classes) {
  std::array<bool, 256> present{};
  for (int v = 0; v < labels.rows; ++v) {
    const uint8_t* row = labels.ptr<uint8_t>(v);
    for (int u = 0; u < labels.cols; ++u) {
      present[row[u]] = true;
    }
  }
  const int panel = 150;
  cv::Mat out(colour.rows, colour.cols + panel, CV_8UC3,
              cv::Scalar(255, 255, 255));
  colour.copyTo(out(cv::Rect(0, 0, colour.cols, colour.rows)));
  int y = 12;
  for (int id = 0; id < 256; ++id) {
    if (!present[id]) {
      continue;
    }
    const auto rgb = classes.Rgb(static_cast<uint8_t>(id));
    const cv::Rect swatch(colour.cols + 10, y, 18, 18);
    cv::rectangle(out, swatch, cv::Scalar(rgb[2], rgb[1], rgb[0]), cv::FILLED);
    cv::rectangle(out, swatch, cv::Scalar(0, 0, 0), 1);
    cv::putText(out, classes.Name(static_cast<uint8_t>(id)),
                {colour.cols + 36, y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += 26;
  }
  return out;
}

}  // namespace povbench
