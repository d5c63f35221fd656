#pragma once

#include <vector>

#include <Eigen/Core>

#include "planners/povnav/planning_frame.h"
#include "planners/povnav/visual_path.h"
#include "world/sensors/camera_model.h"

namespace povbench::povnav {

// Stage 6: the visual-servo features (paper section 3.3).

// Proximity lambda = min over horizon pixels p of |p - p^s| (pixels). A
// column with no navigable pixel (psi = H) has its horizon at the bottom
// edge. `closest` receives the column attaining the minimum.
double Proximity(const std::vector<int>& psi, const PlanningFrame& frame,
                 int* closest = nullptr);

// The horizon point of column u in the planning frame.
Eigen::Vector2d HorizonPoint(const std::vector<int>& psi,
                             const PlanningFrame& frame, int u);

// Alignment phi = angle, in the planning frame, of the path's look-ahead
// point. Positive means the path bends left. The look-ahead point is the
// path point at `lookahead_row` (the HOG when the path ends below it);
// given the free space, it is the farthest path point up to that row whose
// straight line from p^s stays in footprint-free columns. A fixed look-
// ahead cuts the corner of a path that bends round an obstacle, towards the
// obstacle (pure pursuit's failing); the line-of-sight point never does,
// and when an obstacle beside p^s moved the path's start aside it is that
// start, so the robot first turns away.
double Alignment(const VisualPath& path, const PlanningFrame& frame,
                 int lookahead_row, const FreeSpace* free = nullptr,
                 Eigen::Vector2d* lookahead = nullptr);

// |dphi/dyaw| at an image point on the ground: how fast its planning-frame
// angle changes per radian the robot turns, from the calibration (the
// visual servo's interaction term). 1 when the point is not on the ground.
double AlignmentPerYaw(const CameraModel& camera, const PlanningFrame& frame,
                       const Eigen::Vector2d& image_point);

}  // namespace povbench::povnav
