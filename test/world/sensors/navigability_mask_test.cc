#include "world/sensors/navigability_mask.h"

#include <vector>

#include <gtest/gtest.h>

namespace povbench {
namespace {

// The mask is the navigable table read at every pixel, whichever way it
// is computed (a few compares, their inverse, or a lookup table).
TEST(NavigabilityMask, IsTheTableAtEveryPixel) {
  cv::Mat labels(37, 53, CV_8U);
  cv::RNG rng(7);
  rng.fill(labels, cv::RNG::UNIFORM, 0, 256);
  labels(cv::Rect(0, 0, 20, 10)).setTo(3);  // Runs as well as noise.
  auto table_of = [](std::vector<int> navigable, bool rest) {
    NavigableTable t;
    t.fill(rest);
    for (int id : navigable)
      t[id] = !rest;
    return t;
  };
  const std::vector<NavigableTable> tables = {
      table_of({}, false),                   // Nothing navigable.
      table_of({}, true),                    // Everything.
      table_of({3}, false),                  // One class: one compare.
      table_of({3, 200}, false),             // Two.
      table_of({1, 3, 200, 255}, false),     // Four: compares.
      table_of({0, 3, 9}, true),             // All but three: inverted.
      table_of({1, 2, 3, 4, 5, 6}, false)};  // Six: the lookup table.
  // The whole image, and a window of it whose rows are not contiguous.
  const std::vector<cv::Mat> images = {labels, labels(cv::Rect(3, 2, 40, 30))};
  for (size_t t = 0; t < tables.size(); ++t) {
    // One masker for both images, as an episode keeps one for its frames.
    const NavigabilityMasker masker(tables[t]);
    for (const cv::Mat& image : images) {
      cv::Mat mask;
      masker.Apply(image, &mask);
      ASSERT_EQ(mask.type(), CV_8U);
      ASSERT_EQ(mask.size(), image.size());
      for (int r = 0; r < image.rows; ++r) {
        for (int c = 0; c < image.cols; ++c) {
          const bool navigable = tables[t][image.at<uint8_t>(r, c)];
          ASSERT_EQ(mask.at<uint8_t>(r, c), navigable ? 255 : 0)
              << "table " << t << " at (" << r << ", " << c << ") of a "
              << image.cols << " x " << image.rows << " image";
        }
      }
    }
  }
}

}  // namespace
}  // namespace povbench
