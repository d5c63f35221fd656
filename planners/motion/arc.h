#pragma once

#include "planners/motion/footprint_distance.h"

namespace povbench::motion {

// The pose after driving (v, omega) for t from the origin facing +x: a
// unicycle arc, in closed form (a straight line when omega = 0).
FootprintPose ArcPose(double v, double omega, double t);

// The heading part of ArcPose(v, omega, t), which does not depend on v:
// DWA rolls out every v sample on the same omega samples and times, so it
// computes the sine and cosine once per omega and time.
struct ArcTurn {
  double omega;
  double yaw;
  double sin_yaw;
  double cos_yaw;
};
ArcTurn TurnAt(double omega, double t);
// Exactly ArcPose(v, omega, t) for turn = TurnAt(omega, t).
FootprintPose ArcPose(double v, const ArcTurn& turn, double t);

}  // namespace povbench::motion

namespace povbench::motion {

// Fox's admissibility with a reaction delay: holding (v, omega) for one
// control period `dt` and then braking at a_max and alpha_max, the robot
// stops within the `free_time` of the arc known to be clear, in distance
// and in angle.
bool StopsInTime(double v, double omega, double free_time, double dt,
                 double a_max, double alpha_max);

}  // namespace povbench::motion
