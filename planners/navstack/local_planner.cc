#include "planners/navstack/local_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

void GridDistances(const Costmap& map, const std::vector<Vector2i>& seeds,
                   std::vector<int>* distance, const cv::Mat& robot) {
  const int cols = map.cols();
  const int rows = map.rows();
  const size_t n = static_cast<size_t>(cols) * rows;
  distance->assign(n, -1);
  int* d = distance->data();
  // Which cells the distances may enter: MapGrid's below the inscribed
  // cost, and the cells under the robot whatever their cost. The costmaps
  // are continuous single-channel images, so cell i is element i.
  const uint8_t* cost = map.costs().ptr<uint8_t>();
  const uint8_t* under = robot.empty() ? nullptr : robot.ptr<uint8_t>();
  auto open = [&](size_t i) {
    return cost[i] < kInscribedCost || (under != nullptr && under[i] != 0);
  };
  // Breadth first: every cell enters the queue at most once.
  std::vector<int> queue;
  queue.reserve(n);
  for (const Vector2i& c : seeds) {
    if (!map.Holds(c)) {
      continue;
    }
    const int i = c.y() * cols + c.x();
    if (d[i] < 0) {
      d[i] = 0;
      queue.push_back(i);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int x = i % cols;
    const int next = d[i] + 1;
    const int neighbours[4] = {x + 1 < cols ? i + 1 : -1, x > 0 ? i - 1 : -1,
                               i + cols < static_cast<int>(n) ? i + cols : -1,
                               i - cols};
    for (const int j : neighbours) {
      if (j >= 0 && d[j] < 0 && open(j)) {
        d[j] = next;
        queue.push_back(j);
      }
    }
  }
}

cv::Mat RobotCells(const Costmap& map, const Pose2& pose,
                   const Vector2d& footprint) {
  cv::Mat inside = cv::Mat::zeros(map.rows(), map.cols(), CV_8U);
  const Vector2d half = 0.5 * footprint;
  const Eigen::Rotation2Dd r(pose.yaw);
  std::vector<cv::Point> corners;
  for (const Vector2d& k :
       {Vector2d(half.x(), half.y()), Vector2d(-half.x(), half.y()),
        Vector2d(-half.x(), -half.y()), Vector2d(half.x(), -half.y())}) {
    const Vector2i c = map.CellOf(pose.xy() + r * k);
    corners.emplace_back(c.x(), c.y());
  }
  cv::fillConvexPoly(inside, corners, cv::Scalar(255));
  return inside;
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
      const Vector2i cell =
          map.CellOf(a + (b - a) * (static_cast<double>(i) / n));
      if (!map.Holds(cell)) {
        return -1.0;
      }
      const uint8_t cost = map.cost(cell.x(), cell.y());
      if (cost == kLethalCost) {
        return -1.0;
      }
      worst = std::max(worst, static_cast<double>(cost));
    }
  }
  return worst;
}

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

// What generateTrajectory makes of one sample: its cost, or why it has
// none (base_local_planner's -1 and -2).
constexpr double kHits = -1.0;        // Footprint on a lethal cell.
constexpr double kImpossible = -2.0;  // A pose the distances miss.

// base_local_planner's heading_lookahead, m.
constexpr double kHeadingLookahead = 0.325;

}  // namespace

LocalPlanner::LocalPlanner(const LocalPlannerSpec& spec) : spec_(spec) {}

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
  const cv::Mat robot_cells = RobotCells(local, pose, spec_.footprint);
  GridDistances(local, path_cells, &path_distance_, robot_cells);
  GridDistances(local, {local.CellOf(decision.local_goal)}, &goal_distance_,
                robot_cells);
  auto distance_at = [&](const std::vector<int>& d, const Vector2d& p) {
    const Vector2i c = local.CellOf(p);
    const int value = d[static_cast<size_t>(c.y()) * local.cols() + c.x()];
    return value < 0 ? std::numeric_limits<double>::infinity() : value;
  };

  // The window at the controller period, as createTrajectories with
  // dwa: true bounds it.
  const double max_v = std::min(spec_.max_vel_x, robot.v_max);
  const double max_w = std::min(spec_.max_vel_theta, robot.omega_max);
  const double v_hi =
      std::max(std::min(max_v, v + spec_.acc_lim_x * dt), spec_.min_vel_x);
  const double v_lo = std::max(spec_.min_vel_x, v - spec_.acc_lim_x * dt);
  const double w_hi = std::min(max_w, omega + spec_.acc_lim_theta * dt);
  const double w_lo = std::max(-max_w, omega - spec_.acc_lim_theta * dt);
  const int nv = std::max(2, spec_.vx_samples);
  const int nw = std::max(2, spec_.vtheta_samples);
  const double dv = (v_hi - v_lo) / (nv - 1);
  const double dw = (w_hi - w_lo) / (nw - 1);

  std::vector<Vector2d> arc;
  Pose2 end;  // The last pose of the last roll-out, odom frame.
  // generateTrajectory: Euler steps from the robot's pose and velocity
  // toward (cv, cw); the cost at the last pose, or kHits / kImpossible.
  auto roll_out = [&](double cv, double cw) {
    // base_local_planner's step count: note the angular quotient is not
    // multiplied by sim_time, as in generateTrajectory.
    const double by_granularity =
        std::max(std::abs(cv) * spec_.sim_time / spec_.sim_granularity,
                 std::abs(cw) / spec_.angular_sim_granularity);
    const int steps = std::max(
        1, spec_.sim_dt > 0.0
               ? static_cast<int>(std::lround(spec_.sim_time / spec_.sim_dt))
               : static_cast<int>(by_granularity + 0.5));
    const double h = spec_.sim_time / steps;
    Pose2 p = pose;
    double vi = v;
    double wi = omega;
    double occ = 0.0, path = 0.0, goal = 0.0;
    double cost = 0.0;
    if (record_arcs_) {
      arc.assign(1, Vector2d::Zero());
    }
    for (int i = 0; i < steps; ++i) {
      if (!local.Contains(p.xy())) {
        cost = kHits;
        break;
      }
      const double footprint =
          FootprintCostAt(local, p.xy(), p.yaw, spec_.footprint);
      if (footprint < 0.0) {
        cost = kHits;
        break;
      }
      occ = std::max({occ, footprint, double(local.CostAt(p.xy()))});
      path = distance_at(path_distance_, p.xy());
      goal = distance_at(goal_distance_, p.xy());
      if (!std::isfinite(path) || !std::isfinite(goal)) {
        cost = kImpossible;
        break;
      }
      end = p;
      vi = Toward(cv, vi, spec_.acc_lim_x, h);
      wi = Toward(cw, wi, spec_.acc_lim_theta, h);
      p = Pose2{p.x + vi * std::cos(p.yaw) * h, p.y + vi * std::sin(p.yaw) * h,
                p.yaw + wi * h};
      if (record_arcs_) {
        arc.push_back(pose.Inverse(p.xy()));
      }
    }
    if (cost == 0.0) {
      cost = spec_.pdist_scale * path + spec_.gdist_scale * goal +
             spec_.occdist_scale * occ;
    }
    ++decision.candidates;
    decision.valid_candidates += cost >= 0.0;
    if (!record_arcs_) {
      return cost;
    }
    arcs_.push_back(arc);
    arc_scores_.push_back(
        cost >= 0.0 ? -cost : -std::numeric_limits<double>::infinity());
    return cost;
  };
  double best = -1.0;  // base_local_planner's cost: negative is none yet.
  auto take = [&](double cv, double cw, double cost, const char* mode) {
    best = cost;
    decision.action = {cv, cw};
    decision.valid = true;
    decision.mode = mode;
    decision.cost = cost;
  };
  // Forward: for each speed the straight arc, then nw - 1 yaw rates from
  // the window's least (its greatest is never sampled, as in
  // createTrajectories); the strictly cheaper wins. Not while escaping.
  for (int i = 0; i < nv && !escaping_; ++i) {
    const double cv = v_lo + i * dv;
    for (int j = -1; j < nw - 1; ++j) {
      const double cw = j < 0 ? 0.0 : w_lo + j * dw;
      const double cost = roll_out(cv, cw);
      if (cost >= 0.0 && (cost < best || best < 0.0)) {
        take(cv, cw, cost, "forward");
      }
    }
  }
  // In place: the window's yaw rates, each at least min_in_place_vel_theta,
  // taken when no costlier than the best and not within one sample step
  // of zero; of those, the one whose end pose looks (heading_lookahead
  // ahead) at the cell nearest the goal, unless its direction is stuck.
  double heading_distance = std::numeric_limits<double>::max();
  const double unreachable = static_cast<double>(local.cols()) * local.rows();
  for (int i = 0; i < nw; ++i) {
    const double cw = w_lo + i * dw;
    const double turn = cw > 0.0 ? std::max(cw, spec_.min_in_place_vel_theta)
                                 : std::min(cw, -spec_.min_in_place_vel_theta);
    const double cost = roll_out(0.0, turn);
    if (cost < 0.0 || (best >= 0.0 && cost > best) || !(cw > dw || cw < -dw)) {
      continue;
    }
    const Vector2d look =
        end.xy() +
        kHeadingLookahead * Vector2d(std::cos(end.yaw), std::sin(end.yaw));
    if (!local.Contains(look)) {
      continue;
    }
    const double ahead =
        std::min(distance_at(goal_distance_, look), unreachable);
    if (ahead < heading_distance &&
        (cw < 0.0 ? !stuck_negative_ : !stuck_positive_)) {
      heading_distance = ahead;
      take(0.0, turn, cost, "rotate");
    }
  }
  if (decision.valid) {
    UpdateFlags(pose, decision);
    return decision;
  }
  // Nothing valid: back up at escape_vel, even into an obstacle (only an
  // impossible trajectory stops the robot), and sample no forward motion
  // until the robot has moved escape_reset_dist or turned
  // escape_reset_theta.
  const double back = std::max(spec_.escape_vel, -robot.v_max);
  const double cost = back < 0.0 ? roll_out(back, 0.0) : kImpossible;
  if (cost > kImpossible) {
    if (!escaping_) {
      escaping_ = true;
      escaped_at_ = pose;
    }
    take(back, 0.0, std::max(cost, 1.0), "escape");
    UpdateFlags(pose, decision);
    return decision;
  }
  decision.mode = "none";
  return decision;
}

}  // namespace povbench::navstack
