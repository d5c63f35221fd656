#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/motion/trajectory_critic.h"

namespace povbench::dwa {

struct DwaConfig;  // dwa_core.h

// The DWA planners' trajectory critics (the interface: planners/motion/
// trajectory_critic.h). Each scores an arc with a raw value, larger is
// better; the DWA core divides each critic's values by their sum over the
// admissible arcs and weights them by the critic's scale (dwa_core.h).

// A DWA candidate's poses are its arc's at t = k sim_dt, k = 1..steps, in
// the body frame, and its clearance the roll-out's (capped).

// What a DWA decision gives its critics, in the body frame.
struct CriticContext {
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // m
  double v_max = 0.0;                              // m/s, the robot's
};

using Trajectory = motion::Trajectory;
using DwaCritic = motion::TrajectoryCritic<CriticContext>;
using DwaCritics = std::vector<std::unique_ptr<DwaCritic>>;
using DwaCriticRow = motion::CriticRow<DwaConfig, DwaCritic>;

// The DWA's critics, the one list of them (critics.cc): the `critics`
// parameter chooses among their names, each weighted by its
// <name>_weight.
//   heading: 1 - |e| / pi for the bearing error e of the goal from the
//     arc's last pose (1 facing the goal, 0 facing away);
//   clearance: the clearance along the arc, m;
//   velocity: v / v_max (0 when v_max is 0).
std::span<const DwaCriticRow> CriticTable();
// Their names, in the table's order.
const std::vector<std::string>& CriticNames();

}  // namespace povbench::dwa
