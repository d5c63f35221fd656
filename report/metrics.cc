#include "report/metrics.h"

#include <cmath>
#include <type_traits>

namespace povbench {

namespace {

using E = EpisodeResult;

// The table, in the order of table columns: the core ones (the compute
// column follows them), then the optional ones.
const MetricDef kMetrics[] = {
    {"spl", "", &E::spl, "spl", Pool::kMean, Better::kHigher, "SPL", 3,
     Column::kCore,
     "success weighted by path length, S l / max(p, l) (Anderson et al. "
     "2018)"},
    {"path_length_m", "m", &E::path_length_m, "path_length_common_m",
     Pool::kMeanOverCommon, Better::kLower, "Path m (common)", 2, Column::kCore,
     "distance driven by the body origin; summaries: mean over the pairs "
     "every planner completed"},
    {"optimal_length_m", "m", &E::optimal_length_m, "optimal_length_common_m",
     Pool::kMeanOverCommon, Better::kNone, "", 2, Column::kNone,
     "shortest collision-free path of the robot's inscribed disc to the "
     "goal point"},
    {"time_s", "s", &E::time_s, "time_to_goal_s", Pool::kMeanOverSuccess,
     Better::kLower, "Time s", 1, Column::kCore,
     "simulated time to the end of the episode; summaries: mean over "
     "successes"},
    {"collisions", "", &E::collisions, "collisions", Pool::kCountCollided,
     Better::kLower, "Collisions", 0, Column::kCore,
     "contacts begun; summaries: episodes that ended in a collision"},
    {"min_clearance_m", "m", &E::min_clearance_m, "min_clearance_m",
     Pool::kMean, Better::kHigher, "", 2, Column::kNone,
     "least distance from the footprint to any obstacle or wall (null: "
     "none in the world); summaries: mean of the finite minima",
     true},
    {"nonnavigable_m", "m", &E::nonnavigable_m, "nonnavigable_m", Pool::kMean,
     Better::kLower, "Off-nav m", 2, Column::kWithTerrain,
     "distance driven with the body origin on ground outside the navigable "
     "set"},
    {"near_miss_s", "s", &E::near_miss_s, "near_miss_s", Pool::kMean,
     Better::kLower, "Near-miss s", 2, Column::kWhenPresent,
     "time with the footprint within 0.2 m of an obstacle or wall, counted "
     "at control ticks"},
    {"barn_score", "", &E::barn_score, "barn_score", Pool::kMean,
     Better::kHigher, "BARN score", 3, Column::kWhenPresent,
     "the BARN challenge's score of one trial (scenarios with `barn`)"},

    {"jerk_rms", "m/s^3", &E::jerk_rms, "jerk_rms", Pool::kMean, Better::kLower,
     "", 2, Column::kNone,
     "RMS linear jerk from the measured velocity at control ticks"},
    {"angular_jerk_rms", "rad/s^3", &E::angular_jerk_rms, "", Pool::kNone,
     Better::kLower, "", 2, Column::kNone,
     "RMS angular jerk from the measured yaw rate at control ticks"},
    {"final_distance_m", "m", &E::final_distance_m, "", Pool::kNone,
     Better::kLower, "", 2, Column::kNone,
     "distance from the body origin to the goal at the end"},
    {"actions", "", &E::actions, "", Pool::kNone, Better::kNone, "", 0,
     Column::kNone, "planner calls"},
};

std::string_view PoolName(Pool pool) {
  switch (pool) {
    case Pool::kNone:
      return "none";
    case Pool::kMean:
      return "mean";
    case Pool::kMeanOverSuccess:
      return "mean_over_successes";
    case Pool::kMeanOverCommon:
      return "mean_over_common_pairs";
    case Pool::kCountCollided:
      return "count_collided_episodes";
  }
  return "none";
}

std::string_view BetterName(Better better) {
  switch (better) {
    case Better::kHigher:
      return "higher";
    case Better::kLower:
      return "lower";
    case Better::kNone:
      return "none";
  }
  return "none";
}

}  // namespace

std::span<const MetricDef> EpisodeMetrics() {
  return kMetrics;
}

const MetricDef* FindMetric(std::string_view key) {
  for (const MetricDef& m : kMetrics) {
    if (m.key == key || (!m.summary_key.empty() && m.summary_key == key)) {
      return &m;
    }
  }
  return nullptr;
}

std::optional<double> MetricValue(const MetricDef& metric,
                                  const EpisodeResult& episode) {
  return std::visit(
      [&](auto member) -> std::optional<double> { return episode.*member; },
      metric.member);
}

void SetMetric(const MetricDef& metric, double value, EpisodeResult* episode) {
  std::visit(
      [&](auto member) {
        using T = std::remove_reference_t<decltype(episode->*member)>;
        if constexpr (std::is_same_v<T, int>) {
          episode->*member = static_cast<int>(std::lround(value));
        } else {
          episode->*member = value;
        }
      },
      metric.member);
}

nlohmann::json MetricTableJson() {
  nlohmann::json out = nlohmann::json::array();
  for (const MetricDef& m : kMetrics) {
    out.push_back({{"key", m.key},
                   {"unit", m.unit},
                   {"summary_key", m.summary_key},
                   {"pool", PoolName(m.pool)},
                   {"better", BetterName(m.better)},
                   {"header", m.header},
                   {"decimals", m.decimals},
                   {"doc", m.doc}});
  }
  return out;
}

}  // namespace povbench
