// The visual horizon against its definition, column by column: psi[u] is
// the top row of the navigable run that reaches the image's bottom row in
// column u (the image height when the bottom pixel is blocked, 0 when the
// whole column is navigable).
#include "planners/vision/horizon.h"

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace povbench {
namespace {

std::vector<int> HorizonByColumns(const cv::Mat& mask) {
  std::vector<int> psi(mask.cols);
  for (int u = 0; u < mask.cols; ++u) {
    int v = mask.rows;
    while (v > 0 && mask.at<uint8_t>(v - 1, u) == 255) {
      --v;
    }
    psi[u] = v;
  }
  return psi;
}

TEST(VisualHorizon, HandMadeColumns) {
  // 11 columns (not a multiple of eight) x 6 rows.
  cv::Mat mask(6, 11, CV_8U, cv::Scalar(255));
  mask.at<uint8_t>(5, 0) = 0;  // Blocked at the bottom: psi = 6.
  mask.at<uint8_t>(2, 3) = 0;  // Blocked at row 2: psi = 3.
  mask.at<uint8_t>(0, 9) = 0;  // Only the top row: psi = 1.
  mask.at<uint8_t>(4, 10) = 0;
  mask.at<uint8_t>(1, 10) = 0;  // The lower block counts: psi = 5.
  EXPECT_EQ(VisualHorizon(mask),
            (std::vector<int>{6, 0, 0, 3, 0, 0, 0, 0, 0, 1, 5}));
}

TEST(VisualHorizon, EqualsTheColumnDefinitionOnRandomObstacles) {
  cv::RNG rng(11);
  for (int width : {1, 7, 8, 9, 64, 203}) {
    cv::Mat mask(40, width, CV_8U, cv::Scalar(255));
    for (int n = 0; n < width / 2 + 3; ++n) {
      const int u = rng.uniform(0, width);
      const int v = rng.uniform(0, 40);
      mask(cv::Rect(u, v, 1, rng.uniform(1, 40 - v + 1))).setTo(0);
    }
    EXPECT_EQ(VisualHorizon(mask), HorizonByColumns(mask)) << width;
  }
}

}  // namespace
}  // namespace povbench
