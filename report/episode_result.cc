#include "report/episode_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include "report/metrics.h"
#include "report/trajectory_json.h"

namespace povbench {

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

// A metric's value as written: integers for counts, null for an infinite
// distance (no obstacle at all).
nlohmann::json MetricJson(const MetricDef& m, double value) {
  if (m.infinite_is_null && !std::isfinite(value)) {
    return nullptr;
  }
  if (std::holds_alternative<int EpisodeResult::*>(m.member)) {
    return static_cast<int>(value);
  }
  return value;
}

void ReadMetric(const nlohmann::json& j, const MetricDef& m, EpisodeResult* r) {
  const auto it = j.find(m.key);
  if (it == j.end() || it->is_null()) {
    return;  // Absent, or null for "none": the default stands.
  }
  if (!it->is_number()) {
    throw std::invalid_argument("\"" + std::string(m.key) +
                                "\" is not a number");
  }
  SetMetric(m, it->get<double>(), r);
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

nlohmann::json ToJson(const EpisodeResult& r, TrajectoryForm form) {
  nlohmann::json j = {
      {"scenario", r.scenario},
      {"pair", r.pair},
      {"repeat", r.repeat},
      {"planner", r.planner},
      {"outcome", OutcomeName(r.outcome)},
      {"reason", r.reason},
      {"compute_ms", StatsJson(r.compute_ms)},
      {"compute_cpu_ms", StatsJson(r.compute_cpu_ms)},
      {"compute_hist", HistogramJson(r.compute_hist)},
      {"compute_cpu_hist", HistogramJson(r.compute_cpu_hist)},
  };
  for (const MetricDef& m : EpisodeMetrics()) {
    if (const std::optional<double> value = MetricValue(m, r)) {
      j[m.key] = MetricJson(m, *value);
    }
  }
  for (auto it = r.extra.begin(); it != r.extra.end(); ++it) {
    j[it.key()] = it.value();
  }
  if (!r.trajectory.empty()) {
    if (form == TrajectoryForm::kSecondDifferences) {
      j["trajectory_d2"] = TrajectoryD2Json(r.trajectory);
    } else {
      j["trajectory"] = TrajectorySamplesJson(r.trajectory);
    }
  }
  return j;
}

EpisodeResult EpisodeResultFromJson(const nlohmann::json& j) {
  if (!j.is_object()) {
    throw std::invalid_argument("an episode must be an object");
  }
  for (const char* key : {"scenario", "planner", "outcome"}) {
    if (!j.contains(key) || !j[key].is_string()) {
      throw std::invalid_argument(std::string("missing string \"") + key +
                                  "\"");
    }
  }
  if (!j.contains("pair") || !j["pair"].is_number_integer()) {
    throw std::invalid_argument("missing integer \"pair\"");
  }
  EpisodeResult r;
  r.scenario = j["scenario"].get<std::string>();
  r.pair = j["pair"].get<int>();
  if (j.contains("repeat")) {  // Absent before repeats: the one trial, 0.
    if (!j["repeat"].is_number_integer() || j["repeat"].get<int>() < 0) {
      throw std::invalid_argument("\"repeat\" must be an integer >= 0");
    }
    r.repeat = j["repeat"].get<int>();
  }
  r.planner = j["planner"].get<std::string>();
  r.outcome = OutcomeFromName(j["outcome"].get<std::string>());
  r.reason = j.value("reason", "");
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  std::set<std::string> known = {
      "scenario",         "pair",           "repeat",
      "planner",          "outcome",        "reason",
      "compute_ms",       "compute_cpu_ms", "compute_hist",
      "compute_cpu_hist", "trajectory",     "trajectory_d2"};
  for (const MetricDef& m : EpisodeMetrics()) {
    known.insert(std::string(m.key));
    ReadMetric(j, m, &r);
  }
  if (j.contains("compute_ms"))
    r.compute_ms = StatsFromJson(j["compute_ms"]);
  if (j.contains("compute_cpu_ms")) {
    r.compute_cpu_ms = StatsFromJson(j["compute_cpu_ms"]);
  }
  ReadHistogram(j, "compute_hist", &r.compute_hist);
  // Absent from reports older than the CPU-time gate: left empty.
  ReadHistogram(j, "compute_cpu_hist", &r.compute_cpu_hist);
  if (j.contains("trajectory_d2")) {
    r.trajectory = TrajectoryFromD2(j["trajectory_d2"]);
  } else if (j.contains("trajectory") && j["trajectory"].is_array()) {
    r.trajectory = TrajectoryFromSamples(j["trajectory"]);  // Older reports.
  }
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!known.count(it.key())) {
      r.extra[it.key()] = it.value();
    }
  }
  return r;
}

}  // namespace povbench
