#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/outcome.h"

namespace povbench {

struct ComputeStats {
  double mean = 0.0;  // ms
  double p50 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
  int n = 0;
};
// Statistics of a list of per-action times (ms); p50/p95 by linear
// interpolation between order statistics.
ComputeStats SummarizeTimes(std::vector<double> ms);

// Per-action compute times as a sparse log histogram (50 bins a decade of
// microseconds, about 5 % wide), so that percentiles pool exactly enough
// across episodes, shards and merged reports.
struct TimeHistogram {
  std::map<int, int> bins;

  static int Bin(double ms);
  static double BinCentreMs(int bin);
  void Add(double ms) { ++bins[Bin(ms)]; }
  void Merge(const TimeHistogram& other);
  int count() const;
  double Quantile(double q) const;  // ms; 0 when empty.
};

struct TrajectorySample {
  double t, x, y, yaw, v, omega;
};

// One episode's result: its key, how it ended and its metrics. The metrics'
// JSON keys, units and pooling are declared in report/metrics.h, the one
// place that reads and writes them.
struct EpisodeResult {
  std::string scenario;
  int pair = 0;
  int repeat = 0;  // The trial of the pair, 0..K-1.
  std::string planner;
  Outcome outcome = Outcome::kTimeout;
  std::string reason;  // Why it ended, in words (errors, collisions).
  double time_s = 0.0;
  double path_length_m = 0.0;
  double optimal_length_m = 0.0;
  double spl = 0.0;
  double min_clearance_m = 0.0;  // Footprint to obstacles; inf if none.
  int collisions = 0;
  double nonnavigable_m = 0.0;  // Driven with the body origin off Omega.
  double jerk_rms = 0.0;        // m/s^3, from velocities at control ticks.
  double angular_jerk_rms = 0.0;
  double final_distance_m = 0.0;  // To the goal.
  int actions = 0;
  // Absent from reports made before it was measured.
  std::optional<double> near_miss_s;
  std::optional<double> barn_score;  // Scenarios with `barn` only.
  ComputeStats compute_ms;           // Wall time around the planner call.
  ComputeStats compute_cpu_ms;       // Thread CPU time around it.
  TimeHistogram compute_hist;        // Of compute_ms, for pooled percentiles.
  TimeHistogram compute_cpu_hist;    // Of compute_cpu_ms, likewise.
  std::vector<TrajectorySample> trajectory;  // Optional, at control ticks.
  // Keys this version does not know, kept so that merging and rewriting a
  // report loses nothing.
  nlohmann::json extra = nlohmann::json::object();

  bool success() const { return outcome == Outcome::kSuccess; }
};

// How ToJson writes a trajectory (docs/formats.md): `trajectory`, samples
// [t, x, y, yaw, v, omega] (every run writes this form), or the compact
// `trajectory_d2`, a third of the bytes (`povbench merge
// --compact-trajectories`). Readers take either.
enum class TrajectoryForm { kSamples, kSecondDifferences };

nlohmann::json ToJson(const EpisodeResult& result,
                      TrajectoryForm form = TrajectoryForm::kSamples);
// Throws std::invalid_argument on a malformed entry.
EpisodeResult EpisodeResultFromJson(const nlohmann::json& j);

}  // namespace povbench
