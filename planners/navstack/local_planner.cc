#include "planners/navstack/local_planner.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include <Eigen/Geometry>

#include "planners/dwa/dwa_core.h"
#include "planners/motion/arc.h"

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;
using motion::FootprintPose;

void GridDistances(const Costmap& map, const std::vector<Vector2i>& seeds,
                   std::vector<int>* distance) {
  const int cols = map.cols();
  const int rows = map.rows();
  distance->assign(static_cast<size_t>(cols) * rows, -1);
  std::deque<int> queue;
  for (const Vector2i& c : seeds) {
    if (c.x() < 0 || c.y() < 0 || c.x() >= cols || c.y() >= rows ||
        map.cost(c.x(), c.y()) >= kInscribedCost) {
      continue;
    }
    const int i = c.y() * cols + c.x();
    if ((*distance)[i] < 0) {
      (*distance)[i] = 0;
      queue.push_back(i);
    }
  }
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int x = i % cols;
    const int y = i / cols;
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= cols || ny >= rows) {
        continue;
      }
      const int j = ny * cols + nx;
      if ((*distance)[j] < 0 && map.cost(nx, ny) < kInscribedCost) {
        (*distance)[j] = (*distance)[i] + 1;
        queue.push_back(j);
      }
    }
  }
}

double FootprintCostAt(const Costmap& map, const Vector2d& c, double yaw,
                       const Vector2d& footprint) {
  if (!map.Contains(c)) {
    return -1.0;
  }
  const Vector2d half = 0.5 * footprint;
  // Far from every lethal cell the outline has no cost: skip walking it.
  if (map.ObstacleDistanceAt(c) >
      half.norm() + map.spec().inflation_radius + map.spec().resolution) {
    return map.CostAt(c);
  }
  const Eigen::Rotation2Dd r(yaw);
  const Vector2d corners[4] = {c + r * Vector2d(half.x(), half.y()),
                               c + r * Vector2d(-half.x(), half.y()),
                               c + r * Vector2d(-half.x(), -half.y()),
                               c + r * Vector2d(half.x(), -half.y())};
  double worst = map.CostAt(c);
  const double step = map.spec().resolution;
  for (int e = 0; e < 4; ++e) {
    const Vector2d& a = corners[e];
    const Vector2d& b = corners[(e + 1) % 4];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step));
    for (int i = 0; i <= n; ++i) {
      const Vector2d q = a + (b - a) * (static_cast<double>(i) / n);
      if (!map.Contains(q)) {
        return -1.0;
      }
      const uint8_t cost = map.CostAt(q);
      if (cost == kLethalCost) {
        return -1.0;
      }
      worst = std::max(worst, static_cast<double>(cost));
    }
  }
  return worst;
}

namespace {

// The local costmap and distance maps as the critics read them, in the
// robot's body frame.
class LocalCostmapView : public dwa::CostmapView {
 public:
  LocalCostmapView(const Costmap& map, const Pose2& pose,
                   const std::vector<int>& path, const std::vector<int>& goal,
                   const Vector2d& footprint)
      : map_(map),
        pose_(pose),
        path_(path),
        goal_(goal),
        footprint_(footprint) {}

  double FootprintCost(const FootprintPose& p) const override {
    return FootprintCostAt(map_, pose_.Apply(Vector2d(p.x, p.y)),
                           pose_.yaw + p.yaw, footprint_);
  }
  double PathDistance(double x, double y) const override {
    return Lookup(path_, x, y);
  }
  double GoalDistance(double x, double y) const override {
    return Lookup(goal_, x, y);
  }

 private:
  double Lookup(const std::vector<int>& d, double x, double y) const {
    const Vector2i c = map_.CellOf(pose_.Apply(Vector2d(x, y)));
    if (c.x() < 0 || c.y() < 0 || c.x() >= map_.cols() ||
        c.y() >= map_.rows()) {
      return std::numeric_limits<double>::infinity();
    }
    const int v = d[static_cast<size_t>(c.y()) * map_.cols() + c.x()];
    return v < 0 ? std::numeric_limits<double>::infinity() : v;
  }

  const Costmap& map_;
  Pose2 pose_;
  const std::vector<int>& path_;
  const std::vector<int>& goal_;
  Vector2d footprint_;
};

std::vector<double> Samples(double lo, double hi, int n) {
  if (n <= 1 || hi - lo < 1e-12) {
    return {lo};
  }
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    out[i] = lo + (hi - lo) * i / (n - 1);
  }
  return out;
}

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

// base_local_planner's heading_lookahead, m.
constexpr double kHeadingLookahead = 0.325;
// base_local_planner's escape_reset_dist, m.
constexpr double kEscapeResetDistance = 0.10;

}  // namespace

void LocalPlanner::UpdateOscillationFlags(const Pose2& pose,
                                          const LocalDecision& d) {
  if (!d.valid) {
    return;
  }
  if (d.action.v > 0.0) {
    // Moving on: forget the flags once escape_reset_dist away from where
    // the robot last turned in place.
    if ((pose.xy() - turned_at_).norm() > kEscapeResetDistance) {
      turning_negative_ = turning_positive_ = false;
      stuck_negative_ = stuck_positive_ = false;
    }
    return;
  }
  turned_at_ = pose.xy();
  if (d.action.omega < 0.0) {
    stuck_positive_ = stuck_positive_ || turning_positive_;
    turning_negative_ = true;
  } else if (d.action.omega > 0.0) {
    stuck_negative_ = stuck_negative_ || turning_negative_;
    turning_positive_ = true;
  }
}

LocalPlanner::LocalPlanner(const LocalPlannerSpec& spec) : spec_(spec) {
  critics_ = {
      {"path_distance", spec.pdist_scale, dwa::FindCritic("path_distance")},
      {"goal_distance", spec.gdist_scale, dwa::FindCritic("goal_distance")},
      {"obstacle_cost", spec.occdist_scale, dwa::FindCritic("obstacle_cost")}};
}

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
  const std::vector<Vector2i> path_cells =
      LocalPlanCells(local, pose, plan, &decision.local_goal);
  GridDistances(local, path_cells, &path_distance_);
  GridDistances(local, {local.CellOf(decision.local_goal)}, &goal_distance_);
  const LocalCostmapView view(local, pose, path_distance_, goal_distance_,
                              spec_.footprint);
  dwa::CriticContext context;
  context.goal = pose.Inverse(decision.local_goal);
  context.v_max = spec_.max_vel_x;
  context.costmap = &view;

  RobotSpec limits = robot;
  limits.v_max = std::min(spec_.max_vel_x, robot.v_max);
  limits.omega_max = std::min(spec_.max_vel_theta, robot.omega_max);
  limits.a_max = spec_.acc_lim_x;
  limits.alpha_max = spec_.acc_lim_theta;
  const dwa::Window w =
      dwa::DynamicWindow(v, omega, limits, dt, spec_.min_vel_x);
  const int steps =
      std::max(1, static_cast<int>(std::lround(spec_.sim_time / spec_.sim_dt)));
  std::vector<FootprintPose> poses(steps);
  double best = -std::numeric_limits<double>::infinity();
  // The score of (cv, cw): minus base_local_planner's cost, -inf invalid.
  auto score = [&](double cv, double cw) {
    for (int k = 0; k < steps; ++k) {
      poses[k] = motion::ArcPose(cv, cw, (k + 1) * spec_.sim_dt);
    }
    const dwa::Trajectory t{cv, cw, &poses, 0.0};
    double total = 0.0;
    for (const dwa::Critic& c : critics_) {
      const double value = c.score(t, context);
      if (!std::isfinite(value)) {
        total = -std::numeric_limits<double>::infinity();
        break;
      }
      total += c.scale * value;
    }
    ++decision.candidates;
    decision.valid_candidates += std::isfinite(total);
    std::vector<Vector2d> arc{Vector2d::Zero()};
    for (const FootprintPose& p : poses) {
      arc.emplace_back(p.x, p.y);
    }
    arcs_.push_back(std::move(arc));
    arc_scores_.push_back(total);
    return total;
  };
  auto take = [&](double cv, double cw, double s, const char* mode) {
    best = s;
    decision.action = {cv, cw};
    decision.valid = true;
    decision.mode = mode;
    decision.cost = -s;
  };
  for (double cv : Samples(w.v_lo, w.v_hi, spec_.vx_samples)) {
    for (double cw : Samples(w.omega_lo, w.omega_hi, spec_.vtheta_samples)) {
      const double s = score(cv, cw);
      if (std::isfinite(s) && s > best) {
        take(cv, cw, s, "forward");
      }
    }
  }
  // In place: yaw rates from -max to +max at v = 0, each at least
  // min_in_place_vel_theta, taken when no worse than the best so far; among
  // those, the one whose end pose looks (heading_lookahead ahead) at the
  // cell nearest the goal, and not a direction marked stuck.
  double heading_distance = std::numeric_limits<double>::infinity();
  for (double cw :
       Samples(-limits.omega_max, limits.omega_max, spec_.vtheta_samples)) {
    if (std::abs(cw) < 1e-9) {
      continue;
    }
    const double turn = cw > 0.0 ? std::max(cw, spec_.min_in_place_vel_theta)
                                 : std::min(cw, -spec_.min_in_place_vel_theta);
    const double s = score(0.0, turn);
    if (!std::isfinite(s) || s < best) {
      continue;
    }
    const double end_yaw = turn * spec_.sim_time;
    const double ahead =
        view.GoalDistance(kHeadingLookahead * std::cos(end_yaw),
                          kHeadingLookahead * std::sin(end_yaw));
    const bool allowed = turn < 0.0 ? !stuck_negative_ : !stuck_positive_;
    if (allowed && ahead < heading_distance) {
      heading_distance = ahead;
      take(0.0, turn, s, "rotate");
    }
  }
  UpdateOscillationFlags(pose, decision);
  if (!decision.valid && spec_.escape_vel < 0.0) {
    const double s = score(std::max(spec_.escape_vel, -robot.v_max), 0.0);
    if (std::isfinite(s)) {
      take(std::max(spec_.escape_vel, -robot.v_max), 0.0, s, "escape");
    }
  }
  if (!decision.valid) {
    decision.mode = "none";
  }
  return decision;
}

}  // namespace povbench::navstack
