#include "planners/dwa/dwa_core.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace povbench::dwa {

using Eigen::Vector2d;

Window DynamicWindow(double v, double omega, const RobotSpec& robot, double dt,
                     double v_min) {
  Window w;
  w.v_lo = std::max(v_min, v - robot.a_max * dt);
  w.v_hi = std::min(robot.v_max, v + robot.a_max * dt);
  w.omega_lo = std::max(-robot.omega_max, omega - robot.alpha_max * dt);
  w.omega_hi = std::min(robot.omega_max, omega + robot.alpha_max * dt);
  // A measured velocity outside the limits (after a collision, say) still
  // leaves a non-empty window.
  if (w.v_lo > w.v_hi) {
    w.v_lo = w.v_hi = std::clamp(v, v_min, robot.v_max);
  }
  if (w.omega_lo > w.omega_hi) {
    w.omega_lo = w.omega_hi =
        std::clamp(omega, -robot.omega_max, robot.omega_max);
  }
  return w;
}

namespace {

std::vector<double> Samples(double lo, double hi, int n) {
  if (n <= 1 || hi - lo < 1e-12) {
    return {0.5 * (lo + hi)};
  }
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    out[i] = lo + (hi - lo) * i / (n - 1);
  }
  return out;
}

// Candidate (cv, cw): its arc's poses (into *poses), clearance and, when
// it cannot stop before the first contact, its rejection. `turns` are
// cw's headings at the roll-out times (motion::TurnAt), one per pose.
Candidate RollOut(const DwaConfig& config, const RobotSpec& robot, double dt,
                  double cv, double cw, const motion::ArcTurn* turns, double hx,
                  double hy, const ObstacleField& field,
                  std::vector<FootprintPose>* poses) {
  const int steps = static_cast<int>(poses->size());
  Candidate c;
  c.v = cv;
  c.omega = cw;
  for (int k = 0; k < steps; ++k) {
    (*poses)[k] = motion::ArcPose(cv, turns[k], (k + 1) * config.sim_dt);
  }
  const motion::ArcClearance arc =
      field.ClearanceAlong(*poses, hx, hy, config.clearance_cap);
  c.clearance = arc.least;
  if (arc.contact >= 0) {
    c.collision_time = (arc.contact + 1) * config.sim_dt;
  }
  if (c.collision_time >= 0.0) {
    // Admissible only if the robot, holding the command for one control
    // period and then braking at full deceleration, stops within the
    // part of the arc known to be free (up to the last free sample),
    // in distance and in angle.
    const double free_time = c.collision_time - config.sim_dt;
    const bool stops = motion::StopsInTime(cv, cw, free_time, dt, robot.a_max,
                                           robot.alpha_max);
    if (!stops) {
      c.rejection = Rejection::kCollision;
    }
  }
  return c;
}

// Scores the admissible candidates: each critic's value over its sum across
// them, weighted by its scale, summed in the critics' order; sets best.
void Score(const DwaCritics& critics, DwaDecision* decision) {
  const size_t n = critics.size();
  std::vector<double> sums(n, 0.0);
  for (size_t i = 0; i < decision->candidates.size(); ++i) {
    if (decision->candidates[i].rejection == Rejection::kNone) {
      for (size_t k = 0; k < n; ++k) {
        sums[k] += decision->critic_values[i * n + k];
      }
    }
  }
  auto part = [](double x, double sum) { return sum > 0.0 ? x / sum : 0.0; };
  double best_score = -1.0;
  for (size_t i = 0; i < decision->candidates.size(); ++i) {
    Candidate& c = decision->candidates[i];
    if (c.rejection != Rejection::kNone) {
      continue;
    }
    const double* values = &decision->critic_values[i * n];
    // The first term starts the sum (not 0 + it) to keep the order of the
    // arithmetic of the fixed three-term objective this replaced.
    double score = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const double term = critics[k]->scale() * part(values[k], sums[k]);
      score = k == 0 ? term : score + term;
    }
    c.score = score;
    if (c.score > best_score) {
      best_score = c.score;
      decision->best = static_cast<int>(i);
    }
  }
}

// No admissible arc: turn in place towards the side whose rotation keeps
// more clearance (tie: towards the goal).
Action TurnInPlace(const DwaConfig& config, const RobotSpec& robot,
                   const Vector2d& goal, double hx, double hy,
                   const ObstacleField& field) {
  const double probe = 0.35;  // rad, about 20 degrees
  const double left =
      field.Clearance({0.0, 0.0, probe}, hx, hy, config.clearance_cap);
  const double right =
      field.Clearance({0.0, 0.0, -probe}, hx, hy, config.clearance_cap);
  double side = left > right ? 1.0 : (right > left ? -1.0 : 0.0);
  if (side == 0.0) {
    side = goal.y() >= 0.0 ? 1.0 : -1.0;
  }
  return {0.0, side * config.turn_rate * robot.omega_max};
}

}  // namespace

DwaCritics MakeCritics(const DwaConfig& config) {
  return motion::MakeCritics(CriticTable(), SplitList(config.critics), config,
                             "critics");
}

double DwaDecision::CriticValue(size_t i, const std::string& name) const {
  for (size_t k = 0; k < critic_names.size(); ++k) {
    if (critic_names[k] == name) {
      return critic_values.at(i * critic_names.size() + k);
    }
  }
  throw std::out_of_range("no critic " + name);
}

namespace {

// The window's (v, omega) samples rolled out, each scored by every critic
// in order (a negative value rejects the candidate, unless its collision
// already has), into *decision.
void RollOutAll(const DwaConfig& config, const DwaCritics& critics,
                const RobotSpec& robot, double dt, const Window& window,
                double hx, double hy, const ObstacleField& field,
                DwaDecision* decision) {
  const int steps = std::max(
      1, static_cast<int>(std::lround(config.sim_time / config.sim_dt)));
  std::vector<FootprintPose> poses(steps);
  const std::vector<double> omegas =
      Samples(window.omega_lo, window.omega_hi, config.omega_samples);
  // The headings along each omega's arcs, shared by every v sample.
  std::vector<motion::ArcTurn> turns;
  turns.reserve(omegas.size() * steps);
  for (double cw : omegas) {
    for (int k = 0; k < steps; ++k) {
      turns.push_back(motion::TurnAt(cw, (k + 1) * config.sim_dt));
    }
  }
  for (double cv : Samples(window.v_lo, window.v_hi, config.v_samples)) {
    for (size_t iw = 0; iw < omegas.size(); ++iw) {
      const double cw = omegas[iw];
      Candidate c = RollOut(config, robot, dt, cv, cw, &turns[iw * steps], hx,
                            hy, field, &poses);
      decision->rejected_collision += c.rejection == Rejection::kCollision;
      const Trajectory t{cv, cw, &poses, c.clearance};
      for (const std::unique_ptr<DwaCritic>& critic : critics) {
        const double value = critic->Score(t);
        decision->critic_values.push_back(value);
        if (value < 0.0 && c.rejection == Rejection::kNone) {
          c.rejection = Rejection::kCritic;
          ++decision->rejected_critic;
        }
      }
      decision->candidates.push_back(c);
    }
  }
}

}  // namespace

DwaDecision Decide(const DwaConfig& config, DwaCritics* critics,
                   const RobotSpec& robot, double v, double omega, double dt,
                   const Vector2d& goal, double goal_tolerance,
                   const ObstacleField& field) {
  DwaDecision decision;
  if (goal.norm() <= goal_tolerance) {
    decision.mode = "at_goal";
    return decision;
  }
  const CriticContext context{goal, robot.v_max};
  for (const std::unique_ptr<DwaCritic>& critic : *critics) {
    decision.critic_names.push_back(critic->name());
    critic->Prepare(context);
  }
  const double hx = 0.5 * robot.footprint.x() + config.margin;
  const double hy = 0.5 * robot.footprint.y() + config.margin;
  const Window window = DynamicWindow(v, omega, robot, dt, config.v_min);
  RollOutAll(config, *critics, robot, dt, window, hx, hy, field, &decision);
  Score(*critics, &decision);
  if (decision.best >= 0) {
    const Candidate& c = decision.candidates[decision.best];
    decision.action = {c.v, c.omega};
    decision.mode = "arc";
    return decision;
  }
  decision.action = TurnInPlace(config, robot, goal, hx, hy, field);
  decision.mode = "no_admissible_arc";
  return decision;
}

DwaDecision Decide(const DwaConfig& config, const RobotSpec& robot, double v,
                   double omega, double dt, const Vector2d& goal,
                   double goal_tolerance, const ObstacleField& field) {
  DwaCritics critics = MakeCritics(config);
  return Decide(config, &critics, robot, v, omega, dt, goal, goal_tolerance,
                field);
}

void TraceCandidates(const DwaConfig& config, const DwaDecision& decision,
                     PlannerTrace* trace) {
  double lo = 1e300, hi = -1e300;
  for (const Candidate& c : decision.candidates) {
    if (c.rejection == Rejection::kNone) {
      lo = std::min(lo, c.score);
      hi = std::max(hi, c.score);
    }
  }
  const int steps = std::max(
      1, static_cast<int>(std::lround(config.sim_time / config.sim_dt)));
  for (size_t i = 0; i < decision.candidates.size(); ++i) {
    const Candidate& c = decision.candidates[i];
    TracePolyline line;
    line.name = c.rejection == Rejection::kNone ? "arc"
                : c.rejection == Rejection::kCollision
                    ? "arc_rejected_collision"
                    : "arc_rejected_critic";
    line.frame = TraceFrame::kBody;
    line.points.emplace_back(0.0, 0.0);
    for (int k = 0; k < steps; ++k) {
      const FootprintPose p = ArcPose(c.v, c.omega, (k + 1) * config.sim_dt);
      line.points.emplace_back(p.x, p.y);
    }
    if (c.rejection == Rejection::kNone) {
      line.score = hi > lo ? (c.score - lo) / (hi - lo) : 1.0;
    } else {
      line.color = {200, 0, 0};
    }
    line.thickness = static_cast<int>(i) == decision.best ? 3 : 1;
    trace->lines.push_back(std::move(line));
  }
  trace->scalars["candidates"] =
      static_cast<double>(decision.candidates.size());
  trace->scalars["rejected_collision"] = decision.rejected_collision;
  // Only when some were: no built-in critic rejects, and the traces of
  // before stay as they were.
  if (decision.rejected_critic > 0) {
    trace->scalars["rejected_critic"] = decision.rejected_critic;
  }
  trace->notes["mode"] = decision.mode;
}

}  // namespace povbench::dwa
