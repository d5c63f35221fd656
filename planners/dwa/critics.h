#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/motion/arc.h"

namespace povbench::dwa {

// Trajectory critics in the style of Nav2's DWB: each scores one candidate
// trajectory and returns a raw value (larger is better); how a planner
// combines the values (DWA: each over its sum across the admissible
// candidates, weighted by the critic's scale) is the planner's own.

// What a decision gives every critic alike, in the body frame. Critics to
// come (path alignment, path distance, for a move_base-like planner) will
// read a global path here; nothing fills it yet.
struct CriticContext {
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // m
  double v_max = 0.0;                              // m/s, the robot's
  const std::vector<Eigen::Vector2d>* path = nullptr;
};

// One candidate: the command held for the roll-out and what it sweeps.
struct Trajectory {
  double v = 0.0;      // m/s
  double omega = 0.0;  // rad/s
  // The arc's poses at t = k sim_dt, k = 1..steps (never empty).
  const std::vector<motion::FootprintPose>* poses = nullptr;
  double clearance = 0.0;  // m, least along the arc (capped)
};

using CriticFn = double (*)(const Trajectory&, const CriticContext&);

// A critic chosen by a planner: its name, its scale (weight) and scorer.
struct Critic {
  std::string name;
  double scale = 1.0;
  CriticFn score = nullptr;
};

// 1 - |e| / pi for the bearing error e of the goal from the arc's last
// pose: 1 facing the goal, 0 facing away.
double HeadingCritic(const Trajectory& t, const CriticContext& context);
// The clearance along the arc, m.
double ClearanceCritic(const Trajectory& t, const CriticContext& context);
// v / v_max (0 when v_max is 0).
double VelocityCritic(const Trajectory& t, const CriticContext& context);

// The critics' names, in the order of their declaration.
const std::vector<std::string>& CriticNames();
// The scorer of the critic `name`, or nullptr when none has that name.
CriticFn FindCritic(const std::string& name);

}  // namespace povbench::dwa
