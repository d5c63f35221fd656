#pragma once

#include <opencv2/core.hpp>

#include "planners/api/observation.h"
#include "planners/api/trace.h"

namespace povbench {

// The planning panel of one tick (render/planning_panel.h) at its natural
// size, as a BGR image: the label view beside the planner's image with the
// trace over it, and the legend under both.
cv::Mat RenderPlanningImage(const cv::Mat& labels, const Observation& obs,
                            const PlannerTrace& trace);

}  // namespace povbench
