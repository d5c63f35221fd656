#include <algorithm>
#include <cmath>
#include <numeric>

#include "planners/povnav/features.h"
#include "planners/povnav/goal_corridor.h"
#include "planners/povnav/hog.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/pareto.h"
#include "planners/povnav/povnav_planner.h"

// POVNav's choice of sub-goal (stages 3-4) and what it does without one;
// the final approach (a povbench addition).

namespace povbench {

using Eigen::Vector2d;
using namespace povnav;  // NOLINT: the stages read better unqualified here.

namespace {

TraceColor Rgb(uint8_t r, uint8_t g, uint8_t b) {
  return {r, g, b};
}

}  // namespace

bool PovNavPlanner::Feasible(const HorizonPixel& px,
                             const std::optional<Vector2d>& previous) const {
  // Reachable by a safe visual path; for the HOG steered at without a path,
  // wide enough for the footprint at its row.
  return FarEnough(px.p, previous) &&
         (config_.variant == Variant::kHogDirect ? free_.WideEnough(px.v, px.u)
                                                 : free_.Reachable(px.v, px.u));
}

std::optional<size_t> PovNavPlanner::ParetoHog(
    const Pog& pog, const std::optional<Vector2d>& previous,
    std::vector<HorizonPixel>* pixels, std::vector<size_t>* pareto) const {
  *pixels = HorizonPixels(psi_, frame_, pog.angle);
  std::vector<Objectives> objectives;
  for (const HorizonPixel& px : *pixels) {
    objectives.push_back({px.f1, px.f2});
  }
  *pareto = ParetoOptimal(objectives);
  // Eq. 5 over the whole Pareto set (Remark 1); the footprint plays no part
  // in the choice, only in the path toward it. min_subgoal (an addition)
  // may rule members out.
  std::vector<size_t> candidates;
  for (size_t i : *pareto) {
    if (FarEnough((*pixels)[i].p, previous)) {
      candidates.push_back(i);
    }
  }
  return SelectHog(*pixels, candidates, pog.point, frame_.Diagonal(), weights_,
                   previous);
}

std::optional<size_t> PovNavPlanner::ParetoThenReachable(
    const Pog& pog, const std::optional<Vector2d>& previous,
    std::vector<HorizonPixel>* pixels, std::vector<size_t>* pareto) const {
  *pixels = HorizonPixels(psi_, frame_, pog.angle);
  std::vector<Objectives> objectives;
  for (const HorizonPixel& px : *pixels) {
    objectives.push_back({px.f1, px.f2});
  }
  *pareto = ParetoOptimal(objectives);
  // The reading reachable_member: eq. 5 ranks the whole Pareto set and the
  // footprint chooses among its members, best first (ties: the leftmost).
  std::vector<double> cost(pareto->size());
  for (size_t k = 0; k < pareto->size(); ++k) {
    const HorizonPixel& px = (*pixels)[(*pareto)[k]];
    cost[k] =
        HogCost(px.p, px.f1, pog.point, frame_.Diagonal(), weights_, previous);
  }
  std::vector<size_t> order(pareto->size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cost[a] < cost[b]; });
  for (size_t k : order) {
    if (Feasible((*pixels)[(*pareto)[k]], previous)) {
      return (*pareto)[k];
    }
  }
  return std::nullopt;
}

std::optional<size_t> PovNavPlanner::SelectByReading(
    const Pog& pog, const std::optional<Vector2d>& previous,
    std::vector<HorizonPixel>* pixels, std::vector<size_t>* shown) const {
  const Vector2d& target = pog.point;
  if (config_.variant == Variant::kNoPareto && !config_.feasible_pareto) {
    const auto best = BestPixelOfImage(
        psi_, frame_, pog.angle, target, weights_, previous,
        [&](const Vector2d& p) { return FarEnough(p, previous); });
    if (!best) {
      return std::nullopt;
    }
    pixels->push_back(*best);
    return 0;
  }
  if (config_.variant == Variant::kNoPareto || config_.feasible_pareto) {
    *shown = FeasibleCandidates(pog.angle, previous, pixels);
    return SelectHog(*pixels, *shown, target, frame_.Diagonal(), weights_,
                     previous);
  }
  if (config_.variant == Variant::kReachableMember) {
    return ParetoThenReachable(pog, previous, pixels, shown);
  }
  return ParetoHog(pog, previous, pixels, shown);
}

std::optional<HorizonPixel> PovNavPlanner::ChooseHog(const Pog& pog,
                                                     const Observation& o,
                                                     PlannerTrace* trace) {
  free_.Compute(psi_, frame_.height, clearance_, frame_.u_s, config_.max_shift);
  // Only povbench's additions remember the last HOG.
  const bool remember = config_.w_persist > 0.0 || config_.min_subgoal > 0.0;
  const std::optional<Vector2d> previous =
      remember ? PredictPreviousHog(o) : std::nullopt;
  std::vector<HorizonPixel> pixels;
  std::vector<size_t> shown;  // The Pareto set, for the trace.
  const std::optional<size_t> hog =
      SelectByReading(pog, previous, &pixels, &shown);
  if (!hog) {
    return std::nullopt;
  }
  const HorizonPixel& target = pixels[*hog];
  previous_hog_ = context_.camera.GroundPoint(target.u + 0.5, target.v + 0.5);
  if (trace != nullptr) {
    if (config_.variant != Variant::kNoPareto) {
      for (size_t i : shown) {
        trace->points.push_back({"pareto",
                                 TraceFrame::kImage,
                                 {pixels[i].u + 0.5, pixels[i].v + 0.5},
                                 Rgb(255, 0, 255),
                                 2});
      }
    }
    trace->points.push_back({"hog",
                             TraceFrame::kImage,
                             {target.u + 0.5, target.v + 0.5},
                             Rgb(0, 90, 255),
                             6});
    trace->scalars["hog_f1"] = target.f1;
    trace->scalars["hog_f2"] = target.f2;
  }
  return target;
}

std::vector<size_t> PovNavPlanner::FeasibleCandidates(
    double goal_angle, const std::optional<Vector2d>& previous,
    std::vector<HorizonPixel>* pixels) const {
  std::vector<size_t> candidates;
  if (config_.variant == Variant::kNoPareto) {
    // The decision space of no_pareto with feasible_pareto: every
    // reachable pixel of I^N is a candidate.
    for (int v = free_.top_row(); v < frame_.height && !free_.blocked(); ++v) {
      for (const Interval* it = free_.ReachBegin(v); it != free_.ReachEnd(v);
           ++it) {
        for (int u = it->lo; u <= it->hi; ++u) {
          HorizonPixel px;
          px.u = u;
          px.v = v;
          px.p = frame_.FromPixel(u, v);
          if (!FarEnough(px.p, previous)) {
            continue;
          }
          px.f1 = Deviation(px.p, goal_angle);
          px.f2 = Distance(px.p);
          candidates.push_back(pixels->size());
          pixels->push_back(px);
        }
      }
    }
    return candidates;
  }
  *pixels = HorizonPixels(psi_, frame_, goal_angle);
  std::vector<size_t> feasible;
  std::vector<Objectives> objectives;
  for (size_t i = 0; i < pixels->size(); ++i) {
    const HorizonPixel& px = (*pixels)[i];
    // The Pareto set is taken over the feasible decisions only.
    if (Feasible(px, previous)) {
      feasible.push_back(i);
      objectives.push_back({px.f1, px.f2});
    }
  }
  for (size_t k : ParetoOptimal(objectives)) {
    candidates.push_back(feasible[k]);
  }
  return candidates;
}

bool PovNavPlanner::FarEnough(const Vector2d& p,
                              const std::optional<Vector2d>& previous) const {
  // A sub-goal nearer than min_subgoal is no sub-goal: the servo would stop
  // short of it, and before a wall the robot would sit still. The HOG being
  // approached stays eligible a little closer, halfway to lambda_stop, or
  // it would vanish as soon as the robot nears it and the HOG would flip
  // elsewhere every time; not down to lambda_stop itself, where the servo
  // stops and the robot would wait before it for ever.
  if (config_.min_subgoal <= 0.0) {
    return true;
  }
  const bool tracked =
      previous && (p - *previous).norm() <= kTrackRadius * frame_.Diagonal();
  const double keep = 0.5 * (lambda_stop_px_ + min_hog_distance_);
  return p.norm() >= (tracked ? keep : min_hog_distance_);
}

std::optional<Vector2d> PovNavPlanner::PredictPreviousHog(
    const Observation& o) const {
  if (!previous_hog_ || mode_ != Mode::kServo) {
    return std::nullopt;
  }
  // Where last tick's HOG (a ground point in B) is now, after moving at the
  // measured velocity for one control period.
  const auto pixel = context_.camera.ProjectGround(
      motion::CarryPoint(*previous_hog_, o.v, o.omega, o.dt));
  if (!pixel) {
    return std::nullopt;
  }
  return frame_.FromImagePoint(pixel->x(), pixel->y());
}

Action PovNavPlanner::Blocked(double theta, PlannerTrace* trace) {
  // No footprint-wide reachable horizon: turn in place towards the half of
  // the image with more navigable space (the larger sum of H - psi), or
  // towards the goal when the halves are equal.
  const int w = static_cast<int>(psi_.size());
  const int h = frame_.height;
  double left = 0.0;
  double right = 0.0;
  for (int u = 0; u < w; ++u) {
    (u < w / 2 ? left : right) += h - psi_[u];
  }
  // Keep turning the same way while blocked, or it would dither. With the
  // goal out of view, turn towards it: turning away would put it behind,
  // and the turn to the goal behind would undo this one for ever.
  if (!config_.blocked_turn) {
    // The paper is silent: the simplest rule turns towards the goal.
    mode_ = Mode::kBlocked;
    servo_.Reset();
    if (trace != nullptr) {
      trace->notes["mode"] = "blocked";
    }
    return {0.0, (theta >= 0.0 ? 1.0 : -1.0) * turn_rate_};
  }
  double side = blocked_side_;
  const double half_fov = 0.5 * context_.camera.HorizontalFov();
  if (side == 0.0 && std::abs(theta) > half_fov) {
    side = theta >= 0.0 ? 1.0 : -1.0;
  }
  if (side == 0.0) {
    side = left > right ? 1.0 : (right > left ? -1.0 : 0.0);
  }
  if (side == 0.0) {
    side = theta >= 0.0 ? 1.0 : -1.0;
  }
  blocked_side_ = side;
  mode_ = Mode::kBlocked;
  servo_.Reset();
  if (trace != nullptr) {
    trace->notes["mode"] = "blocked";
  }
  return {0.0, side * turn_rate_};
}

std::optional<PovNavPlanner::GoalSighting> PovNavPlanner::GoalInView(
    const Observation& o) const {
  const auto pixel = context_.camera.ProjectGround(o.goal_body);
  if (!pixel || o.goal_body.norm() > config_.final_approach) {
    return std::nullopt;
  }
  const int u = static_cast<int>(std::floor(pixel->x()));
  // A goal below the image is in the blind zone in front of the camera:
  // aim at its column on the bottom row. A tall obstacle there would hide
  // the bottom row, so a navigable bottom row means the zone is clear.
  const int v =
      std::min(static_cast<int>(std::floor(pixel->y())), frame_.height - 1);
  if (!CorridorOnNavigableGround(psi_, frame_.height, clearance_.obstacle,
                                 frame_.u_s, u, v)) {
    return std::nullopt;
  }
  return GoalSighting{u, v, pixel->y() >= frame_.height};
}

Action PovNavPlanner::FinalApproach(const GoalSighting& goal, double theta,
                                    const Observation& o, PlannerTrace* trace) {
  // The corridor is clear ground, so the horizon's proximity (a wall the
  // goal sits in front of) must not stop the robot short of the goal; the
  // safety governor still checks every command against the horizon.
  blocked_side_ = 0.0;
  mode_ = Mode::kServo;
  previous_hog_ = context_.camera.GroundPoint(goal.u + 0.5, goal.v + 0.5);
  const Vector2d aim(goal.u + 0.5, goal.v + 0.5);
  // A goal in the blind zone below the image has no pixel to align with
  // (the bottom-row pixel standing in for it lies almost beside p^s, at
  // phi near +-pi/2): steer by its bearing instead, one radian per radian.
  const double phi =
      goal.blind ? theta : PlanningAngle(frame_.FromPixel(goal.u, goal.v));
  const double phi_per_yaw =
      goal.blind ? 1.0 : AlignmentPerYaw(context_.camera, frame_, aim);
  if (trace != nullptr) {
    trace->notes["mode"] = "final_approach";
    trace->points.push_back(
        {"hog", TraceFrame::kImage, aim, Rgb(0, 90, 255), 6});
    trace->scalars["phi"] = phi;
    trace->scalars["theta"] = theta;
  }
  return servo_.Step(lambda_free_px_, phi, o.dt,
                     config_.servo_jacobian ? phi_per_yaw : 1.0,
                     o.goal_body.norm());
}

}  // namespace povbench
