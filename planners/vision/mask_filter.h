#pragma once

#include <opencv2/core.hpp>

namespace povbench {

// An optional clean-up of the navigability mask before the visual horizon
// (povbench's addition; neither POVNav nor i-DWA as published filter it).
// The horizon takes a column's first non-navigable pixel from the bottom,
// so one mis-segmented pixel low in the image cuts the whole column; a
// median filter of radius r (a (2r+1) x (2r+1) window) removes specks of
// fewer than about half the window while a real obstacle, wider than the
// window, keeps its edges. Radius 0 passes the mask through untouched.
class MaskFilter {
 public:
  explicit MaskFilter(int radius) : radius_(radius) {}

  // The filtered mask: `mask` itself when the radius is 0, else a buffer
  // owned by the filter, valid until the next call.
  const cv::Mat& Apply(const cv::Mat& mask);

 private:
  int radius_;
  cv::Mat filtered_;
};

}  // namespace povbench
