#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "render/canvas.h"
#include "render/planning_snapshot.h"
#include "render/trace_text.h"

namespace povbench {

// A top-down view of one tick in the robot's frame (forward up), for a
// planner without a camera, so that its panel shows what it saw: the
// obstacles it was given (full-knowledge planners), the laser's beams and
// returns, the trace's body-frame marks (candidate arcs by score), the
// goal's bearing and the footprint; 6 m ahead, in `where`. `unit` scales
// lines and dots (1 at 13.5 px text).
void DrawBodyView(Canvas& canvas, const cv::Rect2d& where,
                  const PlanningSnapshot& snapshot, double unit);

// The view's own marks for the panel's legend (those the trace does not
// name): the returns, the obstacles, the footprint and the goal.
std::vector<TraceLegendEntry> BodyViewLegend(const PlanningSnapshot& snapshot);

}  // namespace povbench
