#include "planners/povnav/authors/authors_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "planners/povnav/planning_frame.h"
#include "planners/povnav/pog.h"

namespace povbench {

namespace {

using povnav::PlanningFrame;
namespace authors = povnav::authors;

const AuthorsConfig& Validated(const AuthorsConfig& config) {
  config.Validate();
  return config;
}

authors::AuthorsServoGains Gains(const AuthorsConfig& c,
                                 const PlannerContext& context) {
  authors::AuthorsServoGains g;
  g.kp_goal = c.authors_kp_goal;
  g.kd_goal = c.authors_kd_goal;
  g.kp_prox = c.authors_kp_prox;
  g.kd_prox = c.authors_kd_prox;
  g.lambda0 = c.authors_lambda0_px;
  g.prox_band = c.authors_prox_band_px;
  g.kp_phi = c.authors_kp_phi;
  g.kd_phi = c.authors_kd_phi;
  g.phi_unit = c.authors_phi_unit;
  g.lowpass = c.authors_lowpass;
  // The harness refuses actions beyond the robot's limits.
  g.v_max = std::min(c.authors_v_max, context.robot.v_max);
  g.omega_max = std::min(c.authors_omega_max, context.robot.omega_max);
  return g;
}

Eigen::Vector2d PixelCentre(const cv::Point& p) {
  return {p.x + 0.5, p.y + 0.5};
}

void CheckMask(const cv::Mat& mask) {
  if (mask.empty() || mask.type() != CV_8UC1) {
    throw std::invalid_argument(
        "povnav-authors needs a non-empty CV_8U navigability mask");
  }
}

void TracePath(const authors::AuthorsPath& path, PlannerTrace* trace) {
  TracePolyline line{"path", TraceFrame::kImage, {}, {0, 200, 0}, 2};
  for (const cv::Point& node : path.nodes) {
    line.points.push_back(PixelCentre(node));
  }
  trace->lines.push_back(std::move(line));
  trace->points.push_back(
      {"guide", TraceFrame::kImage, PixelCentre(path.guide()), {0, 255, 0}, 4});
}

}  // namespace

AuthorsPovNavPlanner::AuthorsPovNavPlanner(const Config& config,
                                           const PlannerContext& context)
    : config_(Validated(config)),
      hog_{config.authors_w1, config.authors_w2, config.authors_half_width_px},
      path_{config.authors_step_px, config.authors_m,
            config.authors_march_unit},
      servo_(Gains(config, context)) {}

PlannerNeeds AuthorsPovNavPlanner::needs() const {
  PlannerNeeds n;
  n.mask = true;
  return n;
}

std::optional<double> AuthorsPovNavPlanner::Guide(const cv::Mat& mask,
                                                  double theta,
                                                  PlannerTrace* trace) const {
  const PlanningFrame frame = PlanningFrame::BottomCentre(mask.cols, mask.rows);
  const Eigen::Vector2d pog =
      frame.ToImagePoint(povnav::PeripheralOpticGoal(theta, frame).point);
  const std::optional<cv::Point> hog = authors::FindHog(mask, pog, hog_);
  if (trace != nullptr) {
    trace->points.push_back({"pog", TraceFrame::kImage, pog, {255, 0, 0}, 6});
  }
  if (!hog) {
    return std::nullopt;
  }
  const authors::AuthorsPath path = authors::PlanPath(mask, *hog, path_);
  if (trace != nullptr) {
    trace->points.push_back(
        {"hog", TraceFrame::kImage, PixelCentre(*hog), {255, 0, 255}, 6});
    TracePath(path, trace);
  }
  // atan2 of the guide node from p^s, positive to the left (the planning
  // frame's angle), so that a positive omega turns toward it.
  return povnav::PlanningAngle(frame.FromPixel(path.guide().x, path.guide().y));
}

Action AuthorsPovNavPlanner::Act(const Observation& o, PlannerTrace* trace) {
  const double distance = o.goal_body.norm();
  if (distance <= config_.authors_goal_stop) {
    servo_.Reset();
    if (trace != nullptr) {
      trace->notes["mode"] = "at_goal";
    }
    return {0.0, 0.0};
  }
  CheckMask(o.mask);
  const double lambda = authors::BottomRunProximity(o.mask, &psi_);
  const double theta = std::atan2(o.goal_body.y(), o.goal_body.x());
  const std::optional<double> phi = Guide(o.mask, theta, trace);
  const Action action = servo_.Step(distance, lambda, phi, o.dt);
  if (trace != nullptr) {
    trace->notes["mode"] = phi ? "servo" : "no_hog";
    trace->scalars["theta"] = theta;
    trace->scalars["lambda_px"] = lambda;
    if (phi) {
      trace->scalars["phi"] = *phi;
    }
  }
  return action;
}

}  // namespace povbench
