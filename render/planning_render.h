#pragma once

#include <opencv2/core.hpp>

#include "planners/api/observation.h"
#include "planners/api/trace.h"

namespace povbench {

// The planning image of one tick, side by side with the camera's label
// view: the planner's own image (POVNav's navigability image) or the mask,
// with the trace drawn over it (horizon, POG, Pareto set, HOG, path and
// safe boundaries for POVNav; candidate arcs by score for i-DWA, projected
// into the image with the calibration), its scalars with their units
// (counts as integers), and under both a legend naming every mark. BGR.
cv::Mat RenderPlanningImage(const cv::Mat& labels, const Observation& obs,
                            const PlannerTrace& trace);

}  // namespace povbench
