#include "report/episode_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace povbench {

const char* OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kStuck:
      return "stuck";
    case Outcome::kPlannerError:
      return "planner_error";
  }
  return "?";
}

Outcome OutcomeFromName(const std::string& name) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kCollision, Outcome::kTimeout,
                    Outcome::kStuck, Outcome::kPlannerError}) {
    if (name == OutcomeName(o)) {
      return o;
    }
  }
  throw std::invalid_argument("unknown outcome \"" + name + "\"");
}

namespace {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) {
    return 0.0;
  }
  const double position = q * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(position));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (position - lo) * (sorted[hi] - sorted[lo]);
}

// Infinity (no obstacle at all) is written as null.
nlohmann::json Finite(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double NumberOr(const nlohmann::json& j, const char* key, double fallback) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) {
    return fallback;
  }
  if (!it->is_number()) {
    throw std::invalid_argument(std::string("\"") + key + "\" is not a number");
  }
  return it->get<double>();
}

nlohmann::json StatsJson(const ComputeStats& s) {
  return {{"mean", s.mean},
          {"p50", s.p50},
          {"p95", s.p95},
          {"max", s.max},
          {"n", s.n}};
}

ComputeStats StatsFromJson(const nlohmann::json& j) {
  ComputeStats s;
  if (!j.is_object()) {
    return s;
  }
  s.mean = NumberOr(j, "mean", 0.0);
  s.p50 = NumberOr(j, "p50", 0.0);
  s.p95 = NumberOr(j, "p95", 0.0);
  s.max = NumberOr(j, "max", 0.0);
  s.n = static_cast<int>(NumberOr(j, "n", 0.0));
  return s;
}

nlohmann::json HistogramJson(const TimeHistogram& h) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [bin, n] : h.bins) {
    j[std::to_string(bin)] = n;
  }
  return j;
}

void ReadHistogram(const nlohmann::json& j, const char* key, TimeHistogram* h) {
  if (!j.contains(key) || !j[key].is_object()) {
    return;
  }
  for (auto it = j[key].begin(); it != j[key].end(); ++it) {
    if (!it.value().is_number_integer()) {
      throw std::invalid_argument(std::string(key) +
                                  " counts must be integers");
    }
    h->bins[std::stoi(it.key())] = it.value().get<int>();
  }
}

}  // namespace

int TimeHistogram::Bin(double ms) {
  const double us = std::max(ms * 1000.0, 1e-3);
  return static_cast<int>(std::floor(50.0 * std::log10(us)));
}

double TimeHistogram::BinCentreMs(int bin) {
  return std::pow(10.0, (bin + 0.5) / 50.0) / 1000.0;
}

void TimeHistogram::Merge(const TimeHistogram& other) {
  for (const auto& [bin, n] : other.bins) {
    bins[bin] += n;
  }
}

int TimeHistogram::count() const {
  int n = 0;
  for (const auto& [bin, c] : bins) {
    n += c;
  }
  return n;
}

double TimeHistogram::Quantile(double q) const {
  const int n = count();
  if (n == 0) {
    return 0.0;
  }
  // The bin holding the q-th order statistic (nearest rank).
  const double rank = std::clamp(q, 0.0, 1.0) * (n - 1);
  int seen = 0;
  for (const auto& [bin, c] : bins) {
    seen += c;
    if (seen > rank) {
      return BinCentreMs(bin);
    }
  }
  return BinCentreMs(bins.rbegin()->first);
}

ComputeStats SummarizeTimes(std::vector<double> ms) {
  ComputeStats s;
  s.n = static_cast<int>(ms.size());
  if (ms.empty()) {
    return s;
  }
  std::sort(ms.begin(), ms.end());
  s.mean = std::accumulate(ms.begin(), ms.end(), 0.0) / ms.size();
  s.p50 = Quantile(ms, 0.5);
  s.p95 = Quantile(ms, 0.95);
  s.max = ms.back();
  return s;
}

nlohmann::json ToJson(const EpisodeResult& r) {
  nlohmann::json j = {
      {"scenario", r.scenario},
      {"pair", r.pair},
      {"planner", r.planner},
      {"outcome", OutcomeName(r.outcome)},
      {"reason", r.reason},
      {"time_s", r.time_s},
      {"path_length_m", r.path_length_m},
      {"optimal_length_m", r.optimal_length_m},
      {"spl", r.spl},
      {"min_clearance_m", Finite(r.min_clearance_m)},
      {"collisions", r.collisions},
      {"nonnavigable_m", r.nonnavigable_m},
      {"jerk_rms", r.jerk_rms},
      {"angular_jerk_rms", r.angular_jerk_rms},
      {"final_distance_m", r.final_distance_m},
      {"actions", r.actions},
      {"compute_ms", StatsJson(r.compute_ms)},
      {"compute_cpu_ms", StatsJson(r.compute_cpu_ms)},
  };
  j["compute_hist"] = HistogramJson(r.compute_hist);
  j["compute_cpu_hist"] = HistogramJson(r.compute_cpu_hist);
  for (auto it = r.extra.begin(); it != r.extra.end(); ++it) {
    j[it.key()] = it.value();
  }
  if (!r.trajectory.empty()) {
    nlohmann::json t = nlohmann::json::array();
    // Rounded to 0.1 mm, 1e-5 rad and 1 ms: enough for every plot and
    // render, and a paper suite's trajectories fit in a third of the bytes
    // that 17 significant digits take.
    // Dividing by the scale (not multiplying by its inverse) gives the
    // double nearest the decimal, which prints short.
    const auto round = [](double x, double scale) {
      return std::round(x * scale) / scale;
    };
    for (const TrajectorySample& s : r.trajectory) {
      t.push_back({round(s.t, 1e3), round(s.x, 1e4), round(s.y, 1e4),
                   round(s.yaw, 1e5), round(s.v, 1e4), round(s.omega, 1e4)});
    }
    j["trajectory"] = std::move(t);
  }
  return j;
}

EpisodeResult EpisodeResultFromJson(const nlohmann::json& j) {
  if (!j.is_object()) {
    throw std::invalid_argument("an episode must be an object");
  }
  EpisodeResult r;
  for (const char* key : {"scenario", "planner", "outcome"}) {
    if (!j.contains(key) || !j[key].is_string()) {
      throw std::invalid_argument(std::string("missing string \"") + key +
                                  "\"");
    }
  }
  if (!j.contains("pair") || !j["pair"].is_number_integer()) {
    throw std::invalid_argument("missing integer \"pair\"");
  }
  r.scenario = j["scenario"].get<std::string>();
  r.pair = j["pair"].get<int>();
  r.planner = j["planner"].get<std::string>();
  r.outcome = OutcomeFromName(j["outcome"].get<std::string>());
  r.reason = j.value("reason", "");
  r.time_s = NumberOr(j, "time_s", 0.0);
  r.path_length_m = NumberOr(j, "path_length_m", 0.0);
  r.optimal_length_m = NumberOr(j, "optimal_length_m", 0.0);
  r.spl = NumberOr(j, "spl", 0.0);
  r.min_clearance_m =
      NumberOr(j, "min_clearance_m", std::numeric_limits<double>::infinity());
  r.collisions = static_cast<int>(NumberOr(j, "collisions", 0.0));
  r.nonnavigable_m = NumberOr(j, "nonnavigable_m", 0.0);
  r.jerk_rms = NumberOr(j, "jerk_rms", 0.0);
  r.angular_jerk_rms = NumberOr(j, "angular_jerk_rms", 0.0);
  r.final_distance_m = NumberOr(j, "final_distance_m", 0.0);
  r.actions = static_cast<int>(NumberOr(j, "actions", 0.0));
  if (j.contains("compute_ms"))
    r.compute_ms = StatsFromJson(j["compute_ms"]);
  if (j.contains("compute_cpu_ms"))
    r.compute_cpu_ms = StatsFromJson(j["compute_cpu_ms"]);
  ReadHistogram(j, "compute_hist", &r.compute_hist);
  // Absent from reports older than the CPU-time gate: left empty.
  ReadHistogram(j, "compute_cpu_hist", &r.compute_cpu_hist);
  if (j.contains("trajectory") && j["trajectory"].is_array()) {
    for (const auto& s : j["trajectory"]) {
      if (!s.is_array() || s.size() < 6) {
        throw std::invalid_argument(
            "a trajectory sample is [t, x, y, yaw, v, omega]");
      }
      r.trajectory.push_back({s[0].get<double>(), s[1].get<double>(),
                              s[2].get<double>(), s[3].get<double>(),
                              s[4].get<double>(), s[5].get<double>()});
    }
  }
  static const char* kKnown[] = {"scenario",
                                 "pair",
                                 "planner",
                                 "outcome",
                                 "reason",
                                 "time_s",
                                 "path_length_m",
                                 "optimal_length_m",
                                 "spl",
                                 "min_clearance_m",
                                 "collisions",
                                 "nonnavigable_m",
                                 "jerk_rms",
                                 "angular_jerk_rms",
                                 "final_distance_m",
                                 "actions",
                                 "compute_ms",
                                 "compute_cpu_ms",
                                 "compute_hist",
                                 "compute_cpu_hist",
                                 "trajectory"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(std::begin(kKnown), std::end(kKnown), it.key()) ==
        std::end(kKnown)) {
      r.extra[it.key()] = it.value();
    }
  }
  return r;
}

}  // namespace povbench
