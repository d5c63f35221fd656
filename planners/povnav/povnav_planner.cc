#include "planners/povnav/povnav_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planners/povnav/features.h"
#include "planners/povnav/goal_corridor.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/pareto.h"
#include "planners/povnav/pog.h"
#include "planners/povnav/safety_governor.h"
#include "planners/povnav/visual_path.h"
#include "planners/vision/horizon.h"

namespace povbench {

using Eigen::Vector2d;
using namespace povnav;  // NOLINT: the stages read better unqualified here.

namespace {

// Pixel distance from p^s of the ground `forward` metres ahead on the
// centre line: how proximities in metres become the paper's pixels.
double ProximityPixels(const CameraModel& camera, const PlanningFrame& frame,
                       double forward) {
  const auto row = camera.RowOfGroundForward(forward);
  if (!row) {
    return 0.0;
  }
  return std::max(0.0, frame.v_s - *row);
}

ServoGains Gains(const PovNavConfig& p, const PlannerContext& c,
                 const PlanningFrame& frame) {
  ServoGains g;
  g.lambda0 = ProximityPixels(c.camera, frame, p.lambda0);
  g.lambda_stop = ProximityPixels(c.camera, frame, p.lambda_stop);
  g.phi_stop = p.phi_stop;
  g.k_p = p.k_p;
  g.k_d = p.k_d;
  g.tau = p.tau;
  g.v_max = p.speed * c.robot.v_max;
  g.omega_max = c.robot.omega_max;
  g.min_turn_radius = p.min_turn_radius;
  return g;
}

// `config`, once it validates.
const PovNavConfig& Validated(const PovNavConfig& config) {
  config.Validate();
  return config;
}

TraceColor Rgb(uint8_t r, uint8_t g, uint8_t b) {
  return {r, g, b};
}

}  // namespace

std::vector<VariantSpec> PovNavPlanner::DefaultVariants() {
  return {{"povnav"}};
}

PovNavPlanner::PovNavPlanner(const Config& config,
                             const PlannerContext& context)
    : context_(context),
      variant_(Validated(config).variant),
      weights_{config.w1, config.w2, config.w_persist},
      frame_(PlanningFrame::BottomCentre(context.camera.width(),
                                         context.camera.height())),
      clearance_(FootprintClearance(context.camera, context.robot.footprint.y(),
                                    config.footprint_margin)),
      max_shift_(config.max_shift),
      turn_rate_(config.turn_rate * context.robot.omega_max),
      behind_hysteresis_(config.behind_hysteresis),
      safety_(config.safety),
      final_approach_m_(config.final_approach),
      mask_filter_(config.mask.mask_median),
      memory_(config.safety_memory, kMemoryRange),
      servo_(Gains(config, context, frame_)),
      min_hog_distance_(
          ProximityPixels(context.camera, frame_, config.min_subgoal)),
      lambda_stop_px_(
          ProximityPixels(context.camera, frame_, config.lambda_stop)),
      lambda_free_px_(ProximityPixels(context.camera, frame_, config.lambda0)) {
  governor_.horizon = config.safety_horizon;
  const auto row = context.camera.RowOfGroundForward(config.lookahead);
  lookahead_row_ = row ? static_cast<int>(std::floor(*row)) : 0;
}

PlannerNeeds PovNavPlanner::needs() const {
  PlannerNeeds n;
  n.mask = true;
  return n;
}

std::optional<PovNavPlanner::GoalSighting> PovNavPlanner::GoalInView(
    const Observation& o) const {
  const auto pixel = context_.camera.ProjectGround(o.goal_body);
  if (!pixel || o.goal_body.norm() > final_approach_m_) {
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
  return servo_.Step(lambda_free_px_, phi, o.dt, phi_per_yaw);
}

bool PovNavPlanner::FarEnough(const Vector2d& p,
                              const std::optional<Vector2d>& previous) const {
  // A sub-goal nearer than min_subgoal is no sub-goal: the servo would stop
  // short of it, and before a wall the robot would sit still. The HOG being
  // approached stays eligible a little closer, halfway to lambda_stop, or
  // it would vanish as soon as the robot nears it and the HOG would flip
  // elsewhere every time; not down to lambda_stop itself, where the servo
  // stops and the robot would wait before it for ever.
  const bool tracked =
      previous && (p - *previous).norm() <= kTrackRadius * frame_.Diagonal();
  const double keep = 0.5 * (lambda_stop_px_ + min_hog_distance_);
  return p.norm() >= (tracked ? keep : min_hog_distance_);
}

std::vector<size_t> PovNavPlanner::Candidates(
    double goal_angle, const std::optional<Vector2d>& previous,
    std::vector<HorizonPixel>* pixels) const {
  std::vector<size_t> candidates;
  if (variant_ == Variant::kNoPareto) {
    // Ablation: every reachable pixel of I^N is a candidate.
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
    // Wide enough for the footprint at its row; for the full planner also
    // reachable by a safe visual path: the Pareto set is taken over the
    // feasible decisions.
    const bool ok = FarEnough(px.p, previous) &&
                    (variant_ == Variant::kFull ? free_.Reachable(px.v, px.u)
                                                : free_.WideEnough(px.v, px.u));
    if (ok) {
      feasible.push_back(i);
      objectives.push_back({px.f1, px.f2});
    }
  }
  for (size_t k : ParetoOptimal(objectives)) {
    candidates.push_back(feasible[k]);
  }
  return candidates;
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

Action PovNavPlanner::Decide(const Observation& o, PlannerTrace* trace) {
  const double goal_distance = o.goal_body.norm();
  const double theta = std::atan2(o.goal_body.y(), o.goal_body.x());
  if (goal_distance <= o.goal_tolerance) {
    servo_.Reset();
    mode_ = Mode::kStopped;
    if (trace != nullptr) {
      trace->notes["mode"] = "at_goal";
    }
    return {0.0, 0.0};
  }
  // 1. Visual horizon and navigability image.
  VisualHorizon(mask_filter_.Apply(o.mask), &psi_);
  // 2. POG.
  const Pog pog = PeripheralOpticGoal(theta, frame_);
  // 6a. Proximity.
  int closest = 0;
  const double lambda = Proximity(psi_, frame_, &closest);
  if (trace != nullptr) {
    trace->image = NavigabilityImage(psi_, frame_.height);
    TracePolyline horizon{
        "horizon", TraceFrame::kImage, {}, Rgb(255, 230, 0), 2};
    for (int u = 0; u < static_cast<int>(psi_.size()); ++u) {
      horizon.points.emplace_back(u + 0.5,
                                  std::min(psi_[u], frame_.height) + 0.5);
    }
    trace->lines.push_back(std::move(horizon));
    trace->points.push_back({"pog", TraceFrame::kImage,
                             frame_.ToImagePoint(pog.point), Rgb(255, 0, 0),
                             6});
    trace->points.push_back(
        {"lambda", TraceFrame::kImage,
         frame_.ToImagePoint(HorizonPoint(psi_, frame_, closest)),
         Rgb(255, 60, 60), 4});
    trace->scalars["theta"] = theta;
    trace->scalars["lambda_px"] = lambda;
  }
  // The goal behind (POG on the bottom border) turns the robot in place
  // towards it. With hysteresis: while following a path the goal may fall
  // up to `behind_hysteresis` behind the side before the turn starts, and
  // once turning, the robot turns until the POG leaves the bottom border;
  // without it a robot skirting an obstacle dithers at |theta| = pi/2.
  const bool servoing = mode_ == Mode::kServo;
  const bool turn_to_goal =
      pog.behind && (!servoing || std::abs(theta) > std::numbers::pi / 2 +
                                                        behind_hysteresis_);
  if (turn_to_goal || (mode_ == Mode::kTurnToGoal && pog.behind)) {
    mode_ = Mode::kTurnToGoal;
    servo_.Reset();
    blocked_side_ = 0.0;
    if (trace != nullptr) {
      trace->notes["mode"] = "goal_behind";
    }
    return {0.0, (theta >= 0.0 ? 1.0 : -1.0) * turn_rate_};
  }
  // The goal in view with clear ground to it: the paper's HOG always lies
  // on the horizon (and at least min_subgoal away), so a goal just in front
  // of a wall would otherwise never be approached.
  if (final_approach_m_ > 0.0) {
    if (const auto goal = GoalInView(o)) {
      return FinalApproach(*goal, theta, o, trace);
    }
  }
  if (variant_ == Variant::kPog) {
    if (trace != nullptr) {
      trace->notes["mode"] = "servo";
      trace->scalars["phi"] = pog.angle;
    }
    mode_ = Mode::kServo;
    return servo_.Step(lambda, pog.angle, o.dt,
                       AlignmentPerYaw(context_.camera, frame_,
                                       frame_.ToImagePoint(pog.point)));
  }

  // 3-4. Objectives on the horizon, the feasible candidates, the Pareto
  // set and the HOG.
  free_.Compute(psi_, frame_.height, clearance_, frame_.u_s, max_shift_);
  const std::optional<Vector2d> previous = PredictPreviousHog(o);
  std::vector<HorizonPixel> pixels;
  const std::vector<size_t> candidates =
      Candidates(pog.angle, previous, &pixels);
  const auto hog = SelectHog(pixels, candidates, pog.point, frame_.Diagonal(),
                             weights_, previous);
  if (!hog) {
    return Blocked(theta, trace);
  }
  const HorizonPixel& target = pixels[*hog];
  // Remember the HOG as a ground point for the next tick's persistence.
  previous_hog_ = context_.camera.GroundPoint(target.u + 0.5, target.v + 0.5);
  if (trace != nullptr) {
    if (variant_ != Variant::kNoPareto) {
      for (size_t i : candidates) {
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

  // 5-6. The visual path and the alignment feature.
  double phi = PlanningAngle(target.p);
  Vector2d aim(target.u + 0.5, target.v + 0.5);  // Image point phi is of.
  if (variant_ != Variant::kHogDirect) {
    const auto path =
        PlanVisualPath(free_, frame_, target.u, target.v, clearance_.obstacle);
    if (!path) {
      return Blocked(theta, trace);
    }
    Vector2d lookahead;
    phi = Alignment(*path, frame_, lookahead_row_, &free_, &lookahead);
    aim = lookahead;
    if (trace != nullptr) {
      trace->lines.push_back(
          {"path", TraceFrame::kImage, path->points, Rgb(0, 200, 0), 2});
      trace->lines.push_back(
          {"safe_left", TraceFrame::kImage, path->left, Rgb(0, 120, 255), 1});
      trace->lines.push_back(
          {"safe_right", TraceFrame::kImage, path->right, Rgb(0, 120, 255), 1});
      trace->points.push_back(
          {"lookahead", TraceFrame::kImage, lookahead, Rgb(0, 255, 0), 4});
    }
  }
  // 7. Visual servoing.
  blocked_side_ = 0.0;
  mode_ = Mode::kServo;
  const Action action = servo_.Step(
      lambda, phi, o.dt, AlignmentPerYaw(context_.camera, frame_, aim));
  if (trace != nullptr) {
    trace->notes["mode"] = "servo";
    trace->scalars["phi"] = phi;
    trace->scalars["dphi_dt"] = servo_.derivative();
  }
  return action;
}

Action PovNavPlanner::Act(const Observation& o, PlannerTrace* trace) {
  const Action desired = Decide(o, trace);
  if (!safety_) {
    return desired;
  }
  // Decide() computed this frame's horizon; the memory follows every tick,
  // moving or not, so that it stays in step with the motion.
  std::vector<Vector2d> points =
      HorizonGroundPoints(psi_, context_.camera, kGovernorRange);
  memory_.Update(o.v, o.omega, o.dt, points, context_.camera);
  if (desired.v == 0.0 && desired.omega == 0.0) {
    return desired;
  }
  memory_.AppendOutOfView(&points);
  const motion::PointObstacleField horizon(std::move(points));
  const GovernedAction governed =
      GovernCommand(desired, horizon, o.robot, o.dt, governor_);
  if (trace != nullptr) {
    trace->scalars["safety_scale"] = governed.scale;
    if (governed.stopped) {
      trace->notes["safety"] = "stopped";
    }
  }
  return governed.action;
}

}  // namespace povbench
