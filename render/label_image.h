#pragma once

#include <opencv2/core.hpp>

#include "world/scenario/semantic_classes.h"

namespace povbench {

// A label image (CV_8U class ids) in the class colours, as BGR.
// `classes`: the scenario's, so that its declared classes have their colours
// (the built-in ones alone by default).
cv::Mat ColorizeLabels(const cv::Mat& labels,
                       const ClassSet& classes = ClassSet());

// The colour image with a legend of the classes present in `labels` drawn
// in a panel to its right.
cv::Mat WithClassLegend(const cv::Mat& colour, const cv::Mat& labels,
                        const ClassSet& classes = ClassSet());

}  // namespace povbench
