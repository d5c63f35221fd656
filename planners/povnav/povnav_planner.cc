#include "planners/povnav/povnav_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "planners/povnav/authors/authors_planner.h"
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

// The ground the camera sees straight ahead, as "from NEAR m to FAR m" (or
// "to the horizon" when the top row sees no ground), for messages.
std::string VisibleGround(const CameraModel& camera) {
  char text[96];
  const auto near = camera.GroundPoint(0.5 * camera.width(), camera.height());
  const auto far = camera.GroundPoint(0.5 * camera.width(), 0.0);
  if (!near) {
    return "no ground at all";
  }
  if (far) {
    std::snprintf(text, sizeof text, "the ground from %.3g m to %.3g m ahead",
                  near->x(), far->x());
  } else {
    std::snprintf(text, sizeof text, "the ground from %.3g m ahead", near->x());
  }
  return text;
}

// The row (continuous v) that sees the ground `forward` metres ahead on the
// centre line. A threshold in metres must mean what it says: ground the
// camera does not see (the blind zone before the bumper, or beyond the
// image's top) is refused, naming the parameter, rather than silently
// becoming the image's edge.
double VisibleRow(const CameraModel& camera, double forward,
                  const std::string& name) {
  const auto row = camera.RowOfGroundForward(forward);
  if (!row || *row > camera.height() || *row < 0.0) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", forward);
    throw ParamError(name, std::string(value) +
                               " m is not in view: the camera sees " +
                               VisibleGround(camera));
  }
  return *row;
}

// Pixel distance from p^s of the ground `forward` metres ahead on the
// centre line: how proximities in metres become the paper's pixels. 0 m is
// the image's bottom edge (0 px); other distances must be in view.
double ProximityPixels(const CameraModel& camera, const PlanningFrame& frame,
                       double forward, const std::string& name) {
  if (forward == 0.0) {
    return 0.0;
  }
  return std::max(0.0, frame.v_s - VisibleRow(camera, forward, name));
}

ServoGains Gains(const PovNavConfig& p, const PlannerContext& c,
                 const PlanningFrame& frame) {
  ServoGains g;
  g.lambda0 = ProximityPixels(c.camera, frame, p.lambda0, "lambda0");
  g.lambda_stop =
      ProximityPixels(c.camera, frame, p.lambda_stop, "lambda_stop");
  if (g.lambda_stop >= g.lambda0) {
    // The metres are ordered (PovNavConfig's rule); their rows may not be,
    // on a camera whose ground ends between them.
    throw ParamError("lambda_stop",
                     "lies no nearer than lambda0 in this camera's image "
                     "(the servo slows from lambda0 down to a stop at "
                     "lambda_stop)");
  }
  g.phi_stop = p.phi_stop;
  g.k_p = p.k_p;
  g.k_d = p.k_d;
  g.tau = p.tau;
  g.v_max = std::min(p.max_speed, p.speed * c.robot.v_max);
  g.goal_speed_gain = p.goal_speed_gain;
  g.omega_max = c.robot.omega_max;
  g.min_turn_radius = p.min_turn_radius;
  return g;
}

// `config`, once it validates, of a variant this class runs.
const PovNavConfig& Validated(const PovNavConfig& config) {
  config.Validate();
  if (config.variant == PovNavVariant::kAuthors) {
    throw ParamError("variant",
                     "authors is another planner (PovNavPlanner::Create)");
  }
  return config;
}

TraceColor Rgb(uint8_t r, uint8_t g, uint8_t b) {
  return {r, g, b};
}

}  // namespace

std::vector<VariantSpec> PovNavPlanner::DefaultVariants() {
  // povnav: the paper's planner, its closest reading. The other fair
  // readings of the paper (planners/povnav/README.md argues each), named
  // for suites (not run by bare scenarios). povnav+: povbench's improved
  // POVNav (planners/povnav/README.md says what each addition does).
  // Each reading takes its own picks of the tuning grid (reports/tuning/).
  return {{"povnav"},
          {"povnav-reachable",
           {{"variant", "reachable_member"}, {"k_p", 0.8}},
           false},
          {"povnav-feasible", {{"feasible_pareto", true}, {"w2", 2.0}}, false},
          {"povnav-no-pareto",
           {{"variant", "no_pareto"}, {"w2", 2.0}, {"lambda_stop", 1.0}},
           false},
          // The authors' code, and the readings of the two details its
          // description leaves open (planners/povnav/authors/README.md).
          {"povnav-authors", {{"variant", "authors"}}, false},
          {"povnav-authors-deg",
           {{"variant", "authors"}, {"authors_phi_unit", "deg"}},
           false},
          {"povnav-authors-steps",
           {{"variant", "authors"}, {"authors_march_unit", "steps"}},
           false},
          {"povnav-authors-deg-steps",
           {{"variant", "authors"},
            {"authors_phi_unit", "deg"},
            {"authors_march_unit", "steps"}},
           false},
          {"povnav+", {{"behind_hysteresis", 0.6}}}};
}

std::unique_ptr<Planner> PovNavPlanner::Create(const Config& config,
                                               const PlannerContext& context) {
  if (config.variant == Variant::kAuthors) {
    config.Validate();
    return std::make_unique<AuthorsPovNavPlanner>(config.authors, context);
  }
  return std::make_unique<PovNavPlanner>(config, context);
}

PovNavPlanner::PovNavPlanner(const Config& config,
                             const PlannerContext& context)
    : context_(context),
      config_(Validated(config)),
      weights_{config.w1, config.w2, config.w_persist},
      frame_(PlanningFrame::BottomCentre(context.camera.width(),
                                         context.camera.height())),
      clearance_(FootprintClearance(context.camera, context.robot.footprint.y(),
                                    config.footprint_margin)),
      turn_rate_(config.turn_rate * context.robot.omega_max),
      mask_filter_(config.mask.mask_median),
      memory_(config.safety_memory, kMemoryRange),
      servo_(Gains(config, context, frame_)),
      min_hog_distance_(ProximityPixels(context.camera, frame_,
                                        config.min_subgoal, "min_subgoal")),
      lambda_stop_px_(servo_.gains().lambda_stop),
      lambda_free_px_(servo_.gains().lambda0),
      lookahead_row_(static_cast<int>(std::floor(
          VisibleRow(context.camera, config.lookahead, "lookahead")))) {
  governor_.horizon = config.safety_horizon;
}

PlannerNeeds PovNavPlanner::needs() const {
  PlannerNeeds n;
  n.mask = true;
  return n;
}

Pog PovNavPlanner::SeeHorizon(const Observation& o, double theta,
                              PlannerTrace* trace, double* lambda) {
  // 1. Visual horizon and navigability image.
  VisualHorizon(mask_filter_.Apply(o.mask), &psi_);
  // 2. POG.
  const Pog pog = PeripheralOpticGoal(theta, frame_);
  // 6a. Proximity.
  int closest = 0;
  *lambda = Proximity(psi_, frame_, &closest);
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
    trace->scalars["lambda_px"] = *lambda;
  }
  return pog;
}

bool PovNavPlanner::TurnsToGoal(const Pog& pog, double theta) const {
  // The goal behind (POG on the bottom border) turns the robot in place
  // towards it. With behind_hysteresis (an addition): while following a
  // path the goal may fall that much further behind the side before the
  // turn starts, and once turning, the robot turns until the POG leaves
  // the bottom border.
  const bool servoing = mode_ == Mode::kServo;
  const bool turn_to_goal =
      pog.behind &&
      (!servoing ||
       std::abs(theta) > std::numbers::pi / 2 + config_.behind_hysteresis);
  return turn_to_goal || (mode_ == Mode::kTurnToGoal && pog.behind);
}

Action PovNavPlanner::TurnToGoal(double theta, PlannerTrace* trace) {
  mode_ = Mode::kTurnToGoal;
  servo_.Reset();
  blocked_side_ = 0.0;
  if (trace != nullptr) {
    trace->notes["mode"] = "goal_behind";
  }
  return {0.0, (theta >= 0.0 ? 1.0 : -1.0) * turn_rate_};
}

Action PovNavPlanner::Servo(double lambda, double phi, const Vector2d& aim,
                            const Observation& o) {
  const double phi_per_yaw = config_.servo_jacobian
                                 ? AlignmentPerYaw(context_.camera, frame_, aim)
                                 : 1.0;
  return servo_.Step(lambda, phi, o.dt, phi_per_yaw, o.goal_body.norm());
}

Action PovNavPlanner::FollowHog(const HorizonPixel& target, double lambda,
                                double theta, const Observation& o,
                                PlannerTrace* trace) {
  // 5-6. The visual path and the alignment feature.
  double phi = PlanningAngle(target.p);
  Vector2d aim(target.u + 0.5, target.v + 0.5);  // Image point phi is of.
  if (config_.variant != Variant::kHogDirect) {
    // The path runs toward the HOG through the footprint-safe region and
    // ends at the HOG, or at the reachable pixel nearest it when the HOG
    // itself is out of the footprint's reach; blocked only when nothing is
    // reachable at all.
    const auto end = free_.Reachable(target.v, target.u)
                         ? std::optional<FreeSpace::Pixel>({target.u, target.v})
                         : free_.NearestReachable(target.u, target.v);
    if (!end) {
      return Blocked(theta, trace);
    }
    const auto path =
        PlanVisualPath(free_, frame_, end->u, end->v, clearance_.obstacle);
    if (!path) {
      return Blocked(theta, trace);
    }
    if (trace != nullptr && (end->u != target.u || end->v != target.v)) {
      trace->points.push_back({"path_end",
                               TraceFrame::kImage,
                               {end->u + 0.5, end->v + 0.5},
                               Rgb(0, 200, 200),
                               5});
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
  const Action action = Servo(lambda, phi, aim, o);
  if (trace != nullptr) {
    trace->notes["mode"] = "servo";
    trace->scalars["phi"] = phi;
    trace->scalars["dphi_dt"] = servo_.derivative();
  }
  return action;
}

Action PovNavPlanner::Decide(const Observation& o, PlannerTrace* trace) {
  const double theta = std::atan2(o.goal_body.y(), o.goal_body.x());
  if (o.goal_body.norm() <= o.goal_tolerance) {
    servo_.Reset();
    mode_ = Mode::kStopped;
    if (trace != nullptr) {
      trace->notes["mode"] = "at_goal";
    }
    return {0.0, 0.0};
  }
  double lambda = 0.0;
  const Pog pog = SeeHorizon(o, theta, trace, &lambda);
  if (TurnsToGoal(pog, theta)) {
    return TurnToGoal(theta, trace);
  }
  // An addition: the goal in view with clear ground to it. The paper's HOG
  // always lies on the horizon, so a goal just in front of a wall would
  // otherwise never be approached.
  if (config_.final_approach > 0.0) {
    if (const auto goal = GoalInView(o)) {
      return FinalApproach(*goal, theta, o, trace);
    }
  }
  if (config_.variant == Variant::kPog) {
    if (trace != nullptr) {
      trace->notes["mode"] = "servo";
      trace->scalars["phi"] = pog.angle;
    }
    mode_ = Mode::kServo;
    return Servo(lambda, pog.angle, frame_.ToImagePoint(pog.point), o);
  }
  // 3-4. Objectives on the horizon, the Pareto set and the HOG.
  const std::optional<HorizonPixel> hog = ChooseHog(pog, o, trace);
  if (!hog) {
    return Blocked(theta, trace);
  }
  return FollowHog(*hog, lambda, theta, o, trace);
}

Action PovNavPlanner::Act(const Observation& o, PlannerTrace* trace) {
  const Action desired = Decide(o, trace);
  return config_.safety ? Governed(desired, o, trace) : desired;
}

Action PovNavPlanner::Governed(const Action& desired, const Observation& o,
                               PlannerTrace* trace) {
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
