#pragma once

#include <opencv2/core.hpp>

#include "planners/api/config_table.h"

namespace povbench {

// The mask filter's parameter, a fragment of the vision planners' configs
// (ConfigTable::Include).
struct MaskFilterConfig {
  int mask_median = 0;  // px radius; 0: off, as published

  static const ConfigTable<MaskFilterConfig>& Table();
};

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
