#include "planners/vision/mask_filter.h"

#include <opencv2/imgproc.hpp>

namespace povbench {

const ConfigTable<MaskFilterConfig>& MaskFilterConfig::Table() {
  static const ConfigTable<MaskFilterConfig> table =
      ConfigTable<MaskFilterConfig>().Integer(
          "mask_median", &MaskFilterConfig::mask_median, 0, 7,
          "px radius of a median filter on the mask before the horizon, "
          "against specks of mis-segmentation (0: off, as published)");
  return table;
}

const cv::Mat& MaskFilter::Apply(const cv::Mat& mask) {
  if (radius_ <= 0 || mask.empty()) {
    return mask;
  }
  cv::medianBlur(mask, filtered_, 2 * radius_ + 1);
  return filtered_;
}

}  // namespace povbench
