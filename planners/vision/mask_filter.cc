#include "planners/vision/mask_filter.h"

#include <opencv2/imgproc.hpp>

namespace povbench {

const cv::Mat& MaskFilter::Apply(const cv::Mat& mask) {
  if (radius_ <= 0 || mask.empty()) {
    return mask;
  }
  cv::medianBlur(mask, filtered_, 2 * radius_ + 1);
  return filtered_;
}

}  // namespace povbench
