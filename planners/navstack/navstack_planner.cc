#include "planners/navstack/navstack_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "planners/navstack/footprint_cost.h"

namespace povbench {

using Eigen::Vector2d;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// move_base's default recoveries, in order: a clear-costmap reset at
// conservative_reset_distance, a rotation, a reset at four circumscribed
// radii (aggressive), a rotation.
enum class Recovery { kConservativeReset, kRotate, kAggressiveReset };
constexpr Recovery kRecoveries[] = {
    Recovery::kConservativeReset, Recovery::kRotate, Recovery::kAggressiveReset,
    Recovery::kRotate};
constexpr int kRecoveryCount = 4;

const ConfigTable<navstack::CostmapSpec>& CostmapTable() {
  using navstack::CostmapSpec;
  static const ConfigTable<CostmapSpec> costmap =
      ConfigTable<CostmapSpec>()
          .Number("resolution", &CostmapSpec::resolution, 0.01, 0.5,
                  "m per costmap cell")
          .Number("obstacle_range", &CostmapSpec::obstacle_range, 0.1, 30.0,
                  "m: laser returns nearer than this mark obstacles")
          .Number("raytrace_range", &CostmapSpec::raytrace_range, 0.1, 30.0,
                  "m: beams clear free space up to this far")
          .Number("inflation_radius", &CostmapSpec::inflation_radius, 0.0, 5.0,
                  "m of inflated cost around obstacles")
          .Number("cost_scaling_factor", &CostmapSpec::cost_scaling_factor, 0.0,
                  100.0, "1/m, exponential decay of the inflated cost");
  return costmap;
}

// base_local_planner's parameters; its critics' scales come from their
// table, the one list of them.
const ConfigTable<navstack::LocalPlannerSpec>& LocalTable() {
  using S = navstack::LocalPlannerSpec;
  static const ConfigTable<S> local = [] {
    ConfigTable<S> t;
    t.Number("max_vel_x", &S::max_vel_x, 0.01, 10.0, "m/s, top forward speed")
        .Number("min_vel_x", &S::min_vel_x, 0.0, 10.0,
                "m/s, least forward speed of a moving sample")
        .Number("max_vel_theta", &S::max_vel_theta, 0.01, 10.0,
                "rad/s, top yaw rate")
        .Number("min_in_place_vel_theta", &S::min_in_place_vel_theta, 0.0, 10.0,
                "rad/s, least yaw rate of an in-place rotation")
        .Number("acc_lim_x", &S::acc_lim_x, 0.01, 100.0,
                "m/s^2 of the dynamic window")
        .Number("acc_lim_theta", &S::acc_lim_theta, 0.01, 100.0,
                "rad/s^2 of the dynamic window")
        .Number("sim_time", &S::sim_time, 0.1, 10.0,
                "s, how far ahead each sample is rolled out")
        .Number("sim_granularity", &S::sim_granularity, 0.001, 1.0,
                "m between the rolled-out poses")
        .Number("angular_sim_granularity", &S::angular_sim_granularity, 0.001,
                1.0, "rad between the rolled-out poses")
        .Number("sim_dt", &S::sim_dt, 0.0, 1.0,
                "s between the rolled-out poses instead of the "
                "granularities (0: the granularities)")
        .Integer("vx_samples", &S::vx_samples, 1, 100, "forward speed samples")
        .Integer("vtheta_samples", &S::vtheta_samples, 1, 200,
                 "yaw rate samples");
    // pdist_scale, gdist_scale, occdist_scale.
    motion::DeclareWeights(navstack::CostmapCriticTable(), &t);
    t.Number("escape_vel", &S::escape_vel, -1.0, 0.0,
             "m/s backwards when no sample is valid (0: never)")
        .Number("oscillation_reset_dist", &S::oscillation_reset_dist, 0.0, 10.0,
                "m of travel that clears the in-place rotation flags")
        .Number("escape_reset_dist", &S::escape_reset_dist, 0.0, 10.0,
                "m of travel that ends an escape")
        .Number("escape_reset_theta", &S::escape_reset_theta, 0.0, 10.0,
                "rad of turn that ends an escape");
    return t;
  }();
  return local;
}

}  // namespace

const ConfigTable<NavStackConfig>& NavStackConfig::Table() {
  using C = NavStackConfig;
  static const ConfigTable<C> table =
      ConfigTable<C>()
          .Include(&C::costmap, CostmapTable())
          .Number("footprint_length", &C::footprint_length, 0.05, 5.0,
                  "m, the costmap footprint's length (before padding)")
          .Number("footprint_width", &C::footprint_width, 0.05, 5.0,
                  "m, the costmap footprint's width (before padding)")
          .Number("footprint_padding", &C::footprint_padding, 0.0, 1.0,
                  "m added on every side of the footprint")
          .Number("local_size", &C::local_size, 1.0, 100.0,
                  "m, side of the rolling local costmap")
          .Number("global_size", &C::global_size, 1.0, 200.0,
                  "m, side of the global costmap (centred on the start)")
          .Include(&C::local, LocalTable())
          .Number("planner_frequency", &C::planner_frequency, 0.0, 50.0,
                  "Hz of replanning while the costmap changes (0: only "
                  "when the local planner fails)")
          .Number("planner_patience", &C::planner_patience, 0.0, 100.0,
                  "s without a global plan before a recovery")
          .Number("controller_patience", &C::controller_patience, 0.0, 100.0,
                  "s without a valid command before a recovery")
          .Number("oscillation_timeout", &C::oscillation_timeout, 0.0, 100.0,
                  "s without moving oscillation_distance before a recovery "
                  "(0: off)")
          .Number("oscillation_distance", &C::oscillation_distance, 0.0, 10.0,
                  "m that count as progress against oscillation")
          .Number("conservative_reset_distance",
                  &C::conservative_reset_distance, 0.0, 50.0,
                  "m: the first recovery forgets obstacles farther than this")
          .Number("rotate_speed", &C::rotate_speed, 0.05, 10.0,
                  "rad/s of the rotate recovery");
  return table;
}

std::vector<VariantSpec> NavStackPlanner::DefaultVariants() {
  return {{"nav-stack"}};
}

namespace {

navstack::CostmapSpec WithInscribed(const NavStackConfig& c) {
  navstack::CostmapSpec spec = c.costmap;
  spec.inscribed_radius =
      0.5 * std::min(c.footprint_length, c.footprint_width) +
      c.footprint_padding;
  return spec;
}

navstack::LocalPlannerSpec WithFootprint(const NavStackConfig& c) {
  navstack::LocalPlannerSpec spec = c.local;
  spec.footprint = Vector2d(c.footprint_length, c.footprint_width) +
                   Vector2d::Constant(2.0 * c.footprint_padding);
  return spec;
}

}  // namespace

NavStackPlanner::NavStackPlanner(const Config& config,
                                 const PlannerContext& context)
    : config_((config.Validate(), config)),
      context_(context),
      local_planner_(WithFootprint(config)) {
  if (config_.local.min_vel_x > config_.local.max_vel_x) {
    throw ParamError("min_vel_x", "must not exceed max_vel_x");
  }
}

PlannerNeeds NavStackPlanner::needs() const {
  PlannerNeeds n;
  n.laser = true;
  return n;
}

void NavStackPlanner::Sense(const Observation& o) {
  pose_ = o.odometry;
  if (!global_) {
    // The first tick: the goal is fixed in the odom frame, as move_base
    // holds a goal once sent; the global costmap is centred on the start.
    const navstack::CostmapSpec spec = WithInscribed(config_);
    global_ = std::make_unique<navstack::Costmap>(spec, config_.global_size,
                                                  pose_.xy());
    local_ = std::make_unique<navstack::Costmap>(spec, config_.local_size,
                                                 pose_.xy());
    goal_ = pose_.Apply(o.goal_body);
    oscillation_pose_ = pose_.xy();
    oscillation_time_ = o.time;
    last_valid_plan_ = last_valid_control_ = o.time;
  }
  local_->Recentre(pose_.xy());
  if (o.scan != nullptr) {
    map_changed_ = global_->Update(pose_, *o.scan) || map_changed_;
    local_->Update(pose_, *o.scan);
  }
  const double reach = config_.costmap.raytrace_range + 0.5;
  global_->Inflate(pose_.xy(), reach);
  local_->Inflate();
}

void NavStackPlanner::Replan(const Observation& o) {
  last_plan_time_ = o.time;
  map_changed_ = false;
  ++replans_;
  std::vector<Vector2d> plan =
      global_planner_.Plan(*global_, pose_.xy(), goal_);
  if (plan.empty()) {
    if (state_ == State::kPlanning &&
        o.time > last_valid_plan_ + config_.planner_patience) {
      StartRecovery(o.time, "no global plan");
    }
    return;
  }
  plan_ = std::move(plan);
  last_valid_plan_ = o.time;
  if (state_ == State::kPlanning) {
    state_ = State::kControlling;
  }
  if (recovery_reason_ == "no global plan") {
    recovery_index_ = 0;
  }
}

Action NavStackPlanner::Control(const Observation& o) {
  if ((pose_.xy() - oscillation_pose_).norm() >= config_.oscillation_distance) {
    oscillation_pose_ = pose_.xy();
    oscillation_time_ = o.time;
    if (recovery_reason_ == "oscillation") {
      recovery_index_ = 0;
    }
  }
  if (config_.oscillation_timeout > 0.0 &&
      o.time > oscillation_time_ + config_.oscillation_timeout) {
    StartRecovery(o.time, "oscillation");
    return {};
  }
  const navstack::LocalDecision d =
      local_planner_.Decide(*local_, pose_, plan_, o.v, o.omega, o.dt, o.robot);
  last_mode_ = d.mode;
  if (d.valid) {
    last_valid_control_ = o.time;
    if (recovery_reason_ == "no valid command") {
      recovery_index_ = 0;
    }
    return d.action;
  }
  if (o.time > last_valid_control_ + config_.controller_patience) {
    StartRecovery(o.time, "no valid command");
  } else {
    state_ = State::kPlanning;  // Replan at once, as move_base does.
    map_changed_ = true;
    last_plan_time_ = -1e9;
  }
  return {};
}

void NavStackPlanner::StartRecovery(double time, const char* why) {
  recovery_reason_ = why;
  if (recovery_index_ >= kRecoveryCount) {
    state_ = State::kAborted;
    return;
  }
  const Recovery r = kRecoveries[recovery_index_++];
  oscillation_time_ = time;
  if (r == Recovery::kRotate) {
    state_ = State::kRecovering;
    rotated_ = 0.0;
    last_yaw_ = pose_.yaw;
    return;
  }
  const double circumscribed =
      0.5 * std::hypot(config_.footprint_length + 2 * config_.footprint_padding,
                       config_.footprint_width + 2 * config_.footprint_padding);
  const double distance = r == Recovery::kConservativeReset
                              ? config_.conservative_reset_distance
                              : 4.0 * circumscribed;
  global_->ResetBeyond(pose_.xy(), distance);
  local_->ResetBeyond(pose_.xy(), distance);
  global_->Inflate();
  local_->Inflate();
  map_changed_ = true;
  last_plan_time_ = -1e9;
  state_ = State::kPlanning;
}

Action NavStackPlanner::Recover(const Observation& o) {
  rotated_ += std::abs(std::remainder(pose_.yaw - last_yaw_, kTwoPi));
  last_yaw_ = pose_.yaw;
  const double speed = std::min(config_.rotate_speed, o.robot.omega_max);
  // rotate_recovery turns a full circle, stopping where the footprint
  // would meet an obstacle of the local costmap.
  const double ahead = pose_.yaw + speed * o.dt;
  const Vector2d footprint =
      Vector2d(config_.footprint_length, config_.footprint_width) +
      Vector2d::Constant(2.0 * config_.footprint_padding);
  if (rotated_ >= kTwoPi - speed * o.dt ||
      navstack::FootprintCostAt(*local_, pose_.xy(), ahead, footprint) < 0.0) {
    state_ = State::kPlanning;
    map_changed_ = true;
    last_plan_time_ = -1e9;
    return {};
  }
  return {0.0, speed};
}

Action NavStackPlanner::Act(const Observation& o, PlannerTrace* trace) {
  if (o.scan == nullptr) {
    throw std::runtime_error("nav-stack needs the laser scan");
  }
  Sense(o);
  local_planner_.RecordArcs(trace != nullptr);
  Action action;
  if (state_ == State::kRecovering) {
    action = Recover(o);
  }
  if (state_ == State::kPlanning || state_ == State::kControlling) {
    const double period =
        config_.planner_frequency > 0.0 ? 1.0 / config_.planner_frequency : 1e9;
    if (state_ == State::kPlanning || plan_.empty() ||
        (map_changed_ && o.time >= last_plan_time_ + period - 1e-9)) {
      Replan(o);
    }
    if (state_ == State::kControlling) {
      action = Control(o);
    }
  }
  if (trace != nullptr) {
    Trace(o, trace);
  }
  return action;
}

void NavStackPlanner::Trace(const Observation& o, PlannerTrace* trace) const {
  TracePolyline path;
  path.name = "global_plan";
  path.frame = TraceFrame::kBody;
  path.color = {0, 160, 255};
  path.thickness = 2;
  for (const Vector2d& p : plan_) {
    path.points.push_back(pose_.Inverse(p));
  }
  trace->lines.push_back(std::move(path));
  const auto& arcs = local_planner_.arcs();
  for (size_t i = 0; i < arcs.size(); ++i) {
    TracePolyline line;
    line.frame = TraceFrame::kBody;
    line.points = arcs[i];
    const bool valid = std::isfinite(local_planner_.arc_scores()[i]);
    line.name = valid ? "arc" : "arc_rejected_collision";
    if (!valid) {
      line.color = {200, 0, 0};
    }
    trace->lines.push_back(std::move(line));
  }
  static const char* kStates[] = {"planning", "controlling", "recovering",
                                  "aborted"};
  trace->notes["mode"] = kStates[static_cast<int>(state_)];
  trace->notes["local"] = last_mode_;
  trace->scalars["replans"] = replans_;
  trace->scalars["recoveries"] = recovery_index_;
  trace->scalars["plan_points"] = static_cast<double>(plan_.size());
  (void)o;
}

}  // namespace povbench
