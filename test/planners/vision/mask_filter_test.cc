// The optional median filter on the mask, against hand-made masks.
#include "planners/vision/mask_filter.h"

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "planners/vision/horizon.h"

namespace povbench {
namespace {

// 40 x 30, navigable up to row 10 (the rows above are an obstacle wall),
// with single-pixel specks at (5, 25), (20, 15) and (33, 28), and a real
// obstacle 6 columns wide (12..17) from row 20 down to row 24.
cv::Mat SpeckledMask() {
  cv::Mat mask(30, 40, CV_8U, cv::Scalar(255));
  mask.rowRange(0, 10).setTo(0);
  mask.at<uint8_t>(25, 5) = 0;
  mask.at<uint8_t>(15, 20) = 0;
  mask.at<uint8_t>(28, 33) = 0;
  mask(cv::Rect(12, 20, 6, 5)).setTo(0);
  return mask;
}

TEST(MaskFilter, RadiusZeroIsTheMaskItself) {
  const cv::Mat mask = SpeckledMask();
  MaskFilter off(0);
  const cv::Mat& out = off.Apply(mask);
  EXPECT_EQ(out.data, mask.data);  // No copy.
}

TEST(MaskFilter, SpecksGoAndARealObstacleStays) {
  const cv::Mat mask = SpeckledMask();
  // Unfiltered, each speck cuts its column: psi = speck row + 1.
  const std::vector<int> raw = VisualHorizon(mask);
  EXPECT_EQ(raw[5], 26);
  EXPECT_EQ(raw[20], 16);
  EXPECT_EQ(raw[33], 29);
  EXPECT_EQ(raw[14], 25);
  EXPECT_EQ(raw[0], 10);
  // A 3 x 3 median: a lone 0 among eight 255s becomes 255, so those columns
  // see the wall at row 10 again. The 6 x 5 block keeps its inner columns
  // 13..16 whole (at its bottom row 24 a window centred there holds six
  // 0s of nine), and the wall's lower edge stays at row 10 (a window on row
  // 10 holds three 0s, on row 9 six).
  MaskFilter median(1);
  const std::vector<int> filtered = VisualHorizon(median.Apply(mask));
  EXPECT_EQ(filtered[5], 10);
  EXPECT_EQ(filtered[20], 10);
  EXPECT_EQ(filtered[33], 10);
  EXPECT_EQ(filtered[0], 10);
  for (int u = 13; u <= 16; ++u) {
    EXPECT_EQ(filtered[u], 25) << "column " << u;
  }
}

}  // namespace
}  // namespace povbench
