#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/api/config_table.h"
#include "planners/api/observation.h"
#include "planners/api/trace.h"
#include "planners/dwa/critics.h"
#include "planners/motion/arc.h"
#include "planners/motion/obstacle_field.h"

namespace povbench::dwa {

using motion::ArcPose;
using motion::FootprintPose;
using motion::ObstacleField;
using motion::PointObstacleField;
using motion::ShapeObstacleField;

// The Dynamic Window Approach (Fox, Burgard and Thrun, 1997), shared by the
// image DWA and the full-knowledge DWA; only the obstacle field differs.
// The parameters both declare (Table(), in dwa_params.cc).
struct DwaConfig {
  int v_samples = 11;
  int omega_samples = 21;
  double sim_time = 2.0;  // s, arc roll-out horizon
  double sim_dt = 0.1;    // s, roll-out time step
  // Each planner chooses its own weights (on the tuning maps for i-DWA; see
  // planners/dwa/README.md); these are the full-knowledge DWA's.
  double heading_weight = 0.35;   // alpha
  double clearance_weight = 0.3;  // beta
  double velocity_weight = 1.0;   // gamma
  double clearance_cap = 1.5;     // m: "no obstacle on the arc" counts as this
  double margin = 0.05;           // m added around the footprint
  double v_min = 0.0;             // no reversing: the camera looks forward
  double turn_rate = 0.8;         // fraction of omega_max when no arc is safe
  // The critics scoring the admissible arcs (critics.h: their table gives
  // each its weight member above, <name>_weight), in this order.
  std::string critics = "heading,clearance,velocity";

  static const ConfigTable<DwaConfig>& Table();
  // Throws ParamError naming the first field out of its range.
  void Validate() const { Table().Check(*this); }
};

// The critics config.critics names, scaled by their weights. Throws
// ParamError("critics", ...) naming an unknown critic and the known ones.
DwaCritics MakeCritics(const DwaConfig& config);

// The velocities reachable within one control period from the measured
// velocity under the acceleration limits, within the robot's limits.
struct Window {
  double v_lo, v_hi, omega_lo, omega_hi;
};
Window DynamicWindow(double v, double omega, const RobotSpec& robot, double dt,
                     double v_min);

enum class Rejection {
  kNone,
  kCollision,  // It cannot stop before the first contact.
  kCritic,     // A critic scored it negative.
};

struct Candidate {
  double v = 0.0;
  double omega = 0.0;
  double clearance = 0.0;        // m along the arc, capped
  double collision_time = -1.0;  // s, -1 when the arc stays clear
  Rejection rejection = Rejection::kNone;
  double score = 0.0;  // G, after normalisation over admissible arcs
};

struct DwaDecision {
  Action action;
  std::vector<Candidate> candidates;
  int best = -1;  // Index of the chosen candidate, -1 when none.
  int rejected_collision = 0;
  int rejected_critic = 0;
  std::string mode;  // "arc", "no_admissible_arc", "at_goal"
  // The critics' raw values: candidates x critics, row-major, in the order
  // of `critic_names`.
  std::vector<std::string> critic_names;
  std::vector<double> critic_values;

  // The raw value of critic `name` for candidate `i` (throws
  // std::out_of_range when no such critic scored).
  double CriticValue(size_t i, const std::string& name) const;
};

// One DWA decision. Each critic is prepared once (not at the goal), then
// scores every candidate. An arc is admissible when the robot, holding the
// command for one control period `dt` and then braking at a_max and
// alpha_max, stops before the first contact of its footprint (grown by the
// margin) along the roll-out (Fox's admissible velocities, with the
// reaction delay, and measured to the last sample known free), and no
// critic scores it negative. Admissible arcs are scored by G = sum of
// scale_k critic_k (by default alpha heading + beta clearance + gamma
// velocity), each critic's value divided by its sum over the admissible
// arcs (so no term's scale dominates and the weights trade like against
// like). With no admissible arc the robot turns in place towards the side
// whose in-place rotation keeps more clearance; at the goal it stops.
DwaDecision Decide(const DwaConfig& config, DwaCritics* critics,
                   const RobotSpec& robot, double v, double omega, double dt,
                   const Eigen::Vector2d& goal, double goal_tolerance,
                   const ObstacleField& field);
// The same with MakeCritics(config).
DwaDecision Decide(const DwaConfig& config, const RobotSpec& robot, double v,
                   double omega, double dt, const Eigen::Vector2d& goal,
                   double goal_tolerance, const ObstacleField& field);

// The candidate arcs as trace polylines in the body frame, coloured by
// score (admissible) or red (rejected), with counts by reason.
void TraceCandidates(const DwaConfig& config, const DwaDecision& decision,
                     PlannerTrace* trace);

}  // namespace povbench::dwa
