#pragma once

#include <opencv2/core.hpp>

namespace povbench {

// A label image (CV_8U class ids) in the class colours, as BGR.
cv::Mat ColorizeLabels(const cv::Mat& labels);

// The colour image with a legend of the classes present in `labels` drawn
// in a panel to its right.
cv::Mat WithClassLegend(const cv::Mat& colour, const cv::Mat& labels);

}  // namespace povbench
