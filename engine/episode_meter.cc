#include "engine/episode_meter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/fixed_text.h"

namespace povbench {

namespace {

// Root mean square of the second difference of a series over dt^2.
double JerkRms(const std::vector<double>& series, double dt) {
  if (series.size() < 3) {
    return 0.0;
  }
  double sum = 0.0;
  for (size_t i = 2; i < series.size(); ++i) {
    const double j =
        (series[i] - 2.0 * series[i - 1] + series[i - 2]) / (dt * dt * dt);
    sum += j * j;
  }
  return std::sqrt(sum / (series.size() - 2));
}

}  // namespace

EpisodeMeter::EpisodeMeter(const EpisodeSpec& episodes,
                           const Eigen::Vector2d& start,
                           const Eigen::Vector2d& goal, double control_dt)
    : episodes_(episodes),
      goal_(goal),
      control_dt_(control_dt),
      previous_(start),
      goal_distance_((goal - start).norm()),
      best_distance_(goal_distance_),
      min_clearance_(std::numeric_limits<double>::infinity()) {}

void EpisodeMeter::OnTick(double clearance, double v, double omega) {
  min_clearance_ = std::min(min_clearance_, clearance);
  if (clearance < kNearMissDistance) {
    near_miss_ += control_dt_;
  }
  v_series_.push_back(v);
  omega_series_.push_back(omega);
}

void EpisodeMeter::OnStep(const Eigen::Vector2d& position, bool on_navigable) {
  const double moved = (position - previous_).norm();
  path_length_ += moved;
  if (!on_navigable) {
    nonnavigable_ += moved;
  }
  previous_ = position;
  goal_distance_ = (goal_ - position).norm();
  best_distance_ = std::min(best_distance_, goal_distance_);
}

std::optional<std::string> EpisodeMeter::Stuck(double time) {
  progress_.emplace_back(time, best_distance_);
  const double window = episodes_.stuck_window;
  while (progress_.size() > 1 && progress_[1].first <= time - window) {
    progress_.pop_front();
  }
  if (time >= window && progress_.front().first <= time - window + 1e-9 &&
      progress_.front().second - best_distance_ < episodes_.stuck_progress) {
    return "less than " + Rounded(episodes_.stuck_progress) +
           " m of progress in " + Rounded(window) + " s";
  }
  return std::nullopt;
}

void EpisodeMeter::Finish(double final_clearance, EpisodeResult* r) const {
  r->path_length_m = path_length_;
  r->nonnavigable_m = nonnavigable_;
  r->final_distance_m = goal_distance_;
  r->min_clearance_m = std::min(min_clearance_, final_clearance);
  r->near_miss_s = near_miss_;
  r->spl = r->success() ? r->optimal_length_m /
                              std::max(r->path_length_m, r->optimal_length_m)
                        : 0.0;
  r->jerk_rms = JerkRms(v_series_, control_dt_);
  r->angular_jerk_rms = JerkRms(omega_series_, control_dt_);
}

}  // namespace povbench
