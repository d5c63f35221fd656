#include "planners/navstack/local_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "planners/navstack/map_grid.h"

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

namespace {

// The plan's cells from the point nearest the robot on, while they stay in
// the local costmap.
std::vector<Vector2i> LocalPlanCells(const Costmap& map, const Pose2& pose,
                                     const std::vector<Vector2d>& plan,
                                     Vector2d* local_goal) {
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < plan.size(); ++i) {
    const double d = (plan[i] - pose.xy()).squaredNorm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  std::vector<Vector2i> cells;
  *local_goal = plan[nearest];
  for (size_t i = nearest; i < plan.size() && map.Contains(plan[i]); ++i) {
    cells.push_back(map.CellOf(plan[i]));
    *local_goal = plan[i];
  }
  return cells;
}

// base_local_planner's computeNewVelocity: from `now` toward `target` by
// at most acc dt.
double Toward(double target, double now, double acc, double dt) {
  return target > now ? std::min(target, now + acc * dt)
                      : std::max(target, now - acc * dt);
}

// base_local_planner's heading_lookahead, m.
constexpr double kHeadingLookahead = 0.325;

// The cost of the best trajectory so far, -1 when none (base_local_
// planner's best_traj cost: negative is none yet).
double Best(const LocalDecision& d) {
  return d.valid ? d.cost : -1.0;
}

void Take(double cv, double cw, double cost, const char* mode,
          LocalDecision* d) {
  d->action = {cv, cw};
  d->valid = true;
  d->mode = mode;
  d->cost = cost;
}

const GoalDistanceCritic* GoalCritic(const CostmapCritics& critics) {
  for (const std::unique_ptr<CostmapCritic>& c : critics) {
    if (const auto* goal = dynamic_cast<const GoalDistanceCritic*>(c.get())) {
      return goal;
    }
  }
  throw std::invalid_argument(
      "the local planner's critics need a GoalDistanceCritic");
}

}  // namespace

LocalPlanner::LocalPlanner(const LocalPlannerSpec& spec)
    : LocalPlanner(spec, motion::MakeAllCritics(CostmapCriticTable(), spec)) {}

LocalPlanner::LocalPlanner(const LocalPlannerSpec& spec, CostmapCritics critics)
    : spec_(spec),
      critics_(std::move(critics)),
      goal_critic_(GoalCritic(critics_)),
      scores_(critics_.size(), 0.0) {}

LocalDecision LocalPlanner::Decide(const Costmap& local, const Pose2& pose,
                                   const std::vector<Vector2d>& plan, double v,
                                   double omega, double dt,
                                   const RobotSpec& robot) {
  LocalDecision decision;
  arcs_.clear();
  arc_scores_.clear();
  if (plan.empty()) {
    decision.mode = "none";
    return decision;
  }
  PrepareCritics(local, pose, plan, &decision);
  const Samples w = WindowSamples(v, omega, dt, robot);
  const Start start{&local, pose, v, omega};
  if (!escaping_) {
    SampleForward(start, w, &decision);
  }
  SampleRotations(start, w, &decision);
  if (decision.valid || Escape(start, robot, &decision)) {
    UpdateFlags(pose, decision);
    return decision;
  }
  decision.mode = "none";
  return decision;
}

void LocalPlanner::PrepareCritics(const Costmap& local, const Pose2& pose,
                                  const std::vector<Vector2d>& plan,
                                  LocalDecision* d) {
  const std::vector<Vector2i> plan_cells =
      LocalPlanCells(local, pose, plan, &d->local_goal);
  const cv::Mat robot_cells = RobotCells(local, pose, spec_.footprint);
  const CostmapContext context{&local, &plan_cells, d->local_goal,
                               &robot_cells};
  for (const std::unique_ptr<CostmapCritic>& critic : critics_) {
    critic->Prepare(context);
  }
}

LocalPlanner::Samples LocalPlanner::WindowSamples(
    double v, double omega, double dt, const RobotSpec& robot) const {
  const double max_v = std::min(spec_.max_vel_x, robot.v_max);
  const double max_w = std::min(spec_.max_vel_theta, robot.omega_max);
  const double v_hi =
      std::max(std::min(max_v, v + spec_.acc_lim_x * dt), spec_.min_vel_x);
  const double v_lo = std::max(spec_.min_vel_x, v - spec_.acc_lim_x * dt);
  const double w_hi = std::min(max_w, omega + spec_.acc_lim_theta * dt);
  const double w_lo = std::max(-max_w, omega - spec_.acc_lim_theta * dt);
  Samples s;
  s.nv = std::max(2, spec_.vx_samples);
  s.nw = std::max(2, spec_.vtheta_samples);
  s.v_lo = v_lo;
  s.dv = (v_hi - v_lo) / (s.nv - 1);
  s.w_lo = w_lo;
  s.dw = (w_hi - w_lo) / (s.nw - 1);
  return s;
}

// For each speed the straight arc, then nw - 1 yaw rates from the window's
// least (its greatest is never sampled, as in createTrajectories).
void LocalPlanner::SampleForward(const Start& s, const Samples& w,
                                 LocalDecision* d) {
  for (int i = 0; i < w.nv; ++i) {
    const double cv = w.v_lo + i * w.dv;
    for (int j = -1; j < w.nw - 1; ++j) {
      const double cw = j < 0 ? 0.0 : w.w_lo + j * w.dw;
      Pose2 end;
      const double cost = RollOut(s, cv, cw, &end, d);
      if (cost >= 0.0 && (cost < Best(*d) || Best(*d) < 0.0)) {
        Take(cv, cw, cost, "forward", d);
      }
    }
  }
}

// The window's yaw rates, each at least min_in_place_vel_theta, taken when
// no costlier than the best and not within one sample step of zero; of
// those, the one whose end pose looks (heading_lookahead ahead) at the
// cell nearest the goal, unless its direction is stuck.
void LocalPlanner::SampleRotations(const Start& s, const Samples& w,
                                   LocalDecision* d) {
  double heading_distance = std::numeric_limits<double>::max();
  const double unreachable = static_cast<double>(s.map->cols()) * s.map->rows();
  for (int i = 0; i < w.nw; ++i) {
    const double cw = w.w_lo + i * w.dw;
    const double turn = cw > 0.0 ? std::max(cw, spec_.min_in_place_vel_theta)
                                 : std::min(cw, -spec_.min_in_place_vel_theta);
    Pose2 end;
    const double cost = RollOut(s, 0.0, turn, &end, d);
    if (cost < 0.0 || (Best(*d) >= 0.0 && cost > Best(*d)) ||
        !(cw > w.dw || cw < -w.dw)) {
      continue;
    }
    const Vector2d look =
        end.xy() +
        kHeadingLookahead * Vector2d(std::cos(end.yaw), std::sin(end.yaw));
    if (!s.map->Contains(look)) {
      continue;
    }
    const double to_goal = goal_critic_->DistanceAt(look);
    const double ahead = to_goal < 0.0 ? unreachable : to_goal;
    if (ahead < heading_distance &&
        (cw < 0.0 ? !stuck_negative_ : !stuck_positive_)) {
      heading_distance = ahead;
      Take(0.0, turn, cost, "rotate", d);
    }
  }
}

// Back up at escape_vel, even into an obstacle (only an impossible
// trajectory stops the robot), and sample no forward motion until the
// robot has moved escape_reset_dist or turned escape_reset_theta.
bool LocalPlanner::Escape(const Start& s, const RobotSpec& robot,
                          LocalDecision* d) {
  const double back = std::max(spec_.escape_vel, -robot.v_max);
  Pose2 end;
  const double cost = back < 0.0 ? RollOut(s, back, 0.0, &end, d) : kImpossible;
  if (!(cost > kImpossible)) {
    return false;
  }
  if (!escaping_) {
    escaping_ = true;
    escaped_at_ = s.pose;
  }
  Take(back, 0.0, std::max(cost, 1.0), "escape", d);
  return true;
}

// base_local_planner's step count: note the angular quotient is not
// multiplied by sim_time, as in generateTrajectory.
int LocalPlanner::Steps(double cv, double cw) const {
  const double by_granularity =
      std::max(std::abs(cv) * spec_.sim_time / spec_.sim_granularity,
               std::abs(cw) / spec_.angular_sim_granularity);
  return std::max(
      1, spec_.sim_dt > 0.0
             ? static_cast<int>(std::lround(spec_.sim_time / spec_.sim_dt))
             : static_cast<int>(by_granularity + 0.5));
}

// Euler steps from the robot's pose and velocity toward (cv, cw), the
// critics scoring every pose before the step from it.
double LocalPlanner::RollOut(const Start& s, double cv, double cw, Pose2* end,
                             LocalDecision* d) {
  const int steps = Steps(cv, cw);
  const double h = spec_.sim_time / steps;
  Pose2 p = s.pose;
  double vi = s.v;
  double wi = s.omega;
  std::fill(scores_.begin(), scores_.end(), 0.0);
  double refusal = 0.0;
  if (record_arcs_) {
    arc_.assign(1, Vector2d::Zero());
  }
  for (int i = 0; i < steps; ++i) {
    const double cos_yaw = std::cos(p.yaw);
    const double sin_yaw = std::sin(p.yaw);
    refusal = ScorePose({p.x, p.y, p.yaw, cos_yaw, sin_yaw});
    if (refusal < 0.0) {
      break;
    }
    *end = p;
    vi = Toward(cv, vi, spec_.acc_lim_x, h);
    wi = Toward(cw, wi, spec_.acc_lim_theta, h);
    p = Pose2{p.x + vi * cos_yaw * h, p.y + vi * sin_yaw * h, p.yaw + wi * h};
    if (record_arcs_) {
      arc_.push_back(s.pose.Inverse(p.xy()));
    }
  }
  const double cost = refusal < 0.0 ? refusal : WeightedCost();
  ++d->candidates;
  d->valid_candidates += cost >= 0.0;
  if (record_arcs_) {
    arcs_.push_back(arc_);
    arc_scores_.push_back(
        cost >= 0.0 ? -cost : -std::numeric_limits<double>::infinity());
  }
  return cost;
}

double LocalPlanner::ScorePose(const motion::FootprintPose& pose) {
  double refusal = 0.0;
  for (size_t k = 0; k < critics_.size(); ++k) {
    const double s = critics_[k]->ScorePose(pose);
    if (s < 0.0) {
      refusal = refusal < 0.0 ? std::max(refusal, s) : s;
    } else {
      scores_[k] = critics_[k]->Fold(scores_[k], s);
    }
  }
  return refusal;
}

// The first term starts the sum (not 0 + it), to keep the order of
// base_local_planner's pdist path + gdist goal + occdist occ.
double LocalPlanner::WeightedCost() const {
  double cost = 0.0;
  for (size_t k = 0; k < critics_.size(); ++k) {
    const double term = critics_[k]->scale() * scores_[k];
    cost = k == 0 ? term : cost + term;
  }
  return cost;
}

void LocalPlanner::UpdateFlags(const Pose2& pose, const LocalDecision& d) {
  if (!(d.action.v > 0.0)) {
    if (d.action.omega < 0.0) {
      stuck_positive_ = stuck_positive_ || rotating_positive_;
      rotating_negative_ = true;
    } else if (d.action.omega > 0.0) {
      stuck_negative_ = stuck_negative_ || rotating_negative_;
      rotating_positive_ = true;
    }
    rotated_at_ = pose.xy();
  }
  if ((pose.xy() - rotated_at_).norm() > spec_.oscillation_reset_dist) {
    rotating_negative_ = rotating_positive_ = false;
    stuck_negative_ = stuck_positive_ = false;
  }
  const double turned = std::abs(
      std::remainder(pose.yaw - escaped_at_.yaw, 2.0 * std::numbers::pi));
  if ((pose.xy() - escaped_at_.xy()).norm() > spec_.escape_reset_dist ||
      turned > spec_.escape_reset_theta) {
    escaping_ = false;
  }
}

}  // namespace povbench::navstack
