#pragma once

#include <array>
#include <cstdint>

#include <opencv2/core.hpp>

#include "world/scenario/semantic_classes.h"

namespace povbench {

// Makes the navigability mask (255 navigable, 0 not) of label images, for
// one table. A scene has a few navigable classes, so the mask is one pass
// that compares each pixel with the (at most four) classes that differ
// from the majority, one compare each, then flips it if those were the
// non-navigable ones.
// Which classes those are is worked out once, here, not per frame.
class NavigabilityMasker {
 public:
  explicit NavigabilityMasker(const NavigableTable& table);

  void Apply(const cv::Mat& labels, cv::Mat* mask) const;

 private:
  NavigableTable table_;
  // The minority's ids (the last repeated to fill four: repeating an id
  // changes no comparison's outcome), valid when 0 < minority_count_ <= 4.
  std::array<uint8_t, 4> minority_{};
  int minority_count_ = 0;
  bool minority_blocked_ = false;  // The minority is the non-navigable ids.
};

// The same for a one-off image.
cv::Mat NavigabilityMask(const cv::Mat& labels, const NavigableTable& table);
void NavigabilityMask(const cv::Mat& labels, const NavigableTable& table,
                      cv::Mat* mask);

}  // namespace povbench
