#include "report/pair_estimates.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/random.h"
#include "report/metrics.h"
#include "report/report.h"
#include "report/stats.h"

namespace povbench {

namespace {

// One quantity of one pair: the sum of its trials' values and how many
// trials count; a row's estimate is the ratio of the sums over pairs.
struct Tally {
  double sum = 0.0;
  double count = 0.0;
};

// The metrics that get a pair-level interval, by summary key.
constexpr const char* kIntervalMetrics[] = {"spl", "path_length_common_m",
                                            "time_to_goal_s"};

bool Counts(const MetricDef& m, const EpisodeResult& e,
            const std::set<std::string>& common_trials) {
  switch (m.pool) {
    case Pool::kMeanOverSuccess:
      return e.success();
    case Pool::kMeanOverCommon:
      return common_trials.count(TrialKey(e)) > 0;
    default:
      return true;
  }
}

// Per pair (in key order): success, then each interval metric.
std::vector<std::vector<Tally>> TallyByPair(
    const std::vector<const EpisodeResult*>& episodes,
    const std::vector<const MetricDef*>& metrics,
    const std::set<std::string>& common_trials) {
  std::map<std::string, std::vector<Tally>> by_pair;
  for (const EpisodeResult* e : episodes) {
    std::vector<Tally>& t = by_pair[PairKey(*e)];
    t.resize(1 + metrics.size());
    t[0].sum += e->success();
    t[0].count += 1.0;
    for (size_t i = 0; i < metrics.size(); ++i) {
      const std::optional<double> v = MetricValue(*metrics[i], *e);
      if (v && std::isfinite(*v) && Counts(*metrics[i], *e, common_trials)) {
        t[i + 1].sum += *v;
        t[i + 1].count += 1.0;
      }
    }
  }
  std::vector<std::vector<Tally>> out;
  for (auto& [key, t] : by_pair) {
    out.push_back(std::move(t));
  }
  return out;
}

// Percentile intervals of each quantity's ratio of sums over pairs drawn
// with replacement.
std::vector<std::pair<double, double>> ClusterBootstrap(
    const std::vector<std::vector<Tally>>& pairs, size_t quantities,
    uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<double>> draws(quantities);
  const int n = static_cast<int>(pairs.size());
  for (int b = 0; b < kBootstrapDraws; ++b) {
    std::vector<Tally> total(quantities);
    for (int i = 0; i < n; ++i) {
      const std::vector<Tally>& t = pairs[rng.UniformInt(n)];
      for (size_t q = 0; q < quantities; ++q) {
        total[q].sum += t[q].sum;
        total[q].count += t[q].count;
      }
    }
    for (size_t q = 0; q < quantities; ++q) {
      if (total[q].count > 0.0) {
        draws[q].push_back(total[q].sum / total[q].count);
      }
    }
  }
  std::vector<std::pair<double, double>> out;
  for (const std::vector<double>& d : draws) {
    out.emplace_back(Quantile(d, 0.025), Quantile(d, 0.975));
  }
  return out;
}

}  // namespace

PairEstimates EstimateByPair(const std::vector<const EpisodeResult*>& episodes,
                             const std::set<std::string>& common_trials,
                             uint64_t seed) {
  std::vector<const MetricDef*> metrics;
  for (const char* key : kIntervalMetrics) {
    metrics.push_back(FindMetric(key));
  }
  const std::vector<std::vector<Tally>> pairs =
      TallyByPair(episodes, metrics, common_trials);
  PairEstimates est;
  est.pairs = static_cast<int>(pairs.size());
  int mixed = 0;
  for (const std::vector<Tally>& t : pairs) {
    est.max_trials = std::max(est.max_trials, static_cast<int>(t[0].count));
    mixed += t[0].sum > 0.0 && t[0].sum < t[0].count;
  }
  est.sensitivity =
      pairs.empty() ? 0.0 : static_cast<double>(mixed) / est.pairs;
  if (pairs.empty()) {
    return est;
  }
  const auto ci = ClusterBootstrap(pairs, 1 + metrics.size(), seed);
  est.success_ci95 = ci[0];
  for (size_t i = 0; i < metrics.size(); ++i) {
    est.metric_ci95[std::string(metrics[i]->summary_key)] = ci[i + 1];
  }
  return est;
}

int MostTrialsPerPair(const std::vector<const EpisodeResult*>& episodes) {
  std::map<std::string, int> trials;
  int most = 0;
  for (const EpisodeResult* e : episodes) {
    most = std::max(most, ++trials[PairKey(*e)]);
  }
  return most;
}

std::map<std::string, double> PairSuccessProbabilities(
    const std::vector<const EpisodeResult*>& episodes) {
  std::map<std::string, Tally> tally;
  for (const EpisodeResult* e : episodes) {
    Tally& t = tally[PairKey(*e)];
    t.sum += e->success();
    t.count += 1.0;
  }
  std::map<std::string, double> out;
  for (const auto& [key, t] : tally) {
    out[key] = t.sum / t.count;
  }
  return out;
}

std::map<std::string, double> PairMeanPathOfSuccesses(
    const std::vector<const EpisodeResult*>& episodes) {
  std::map<std::string, Tally> tally;
  for (const EpisodeResult* e : episodes) {
    if (e->success()) {
      Tally& t = tally[PairKey(*e)];
      t.sum += e->path_length_m;
      t.count += 1.0;
    }
  }
  std::map<std::string, double> out;
  for (const auto& [key, t] : tally) {
    out[key] = t.sum / t.count;
  }
  return out;
}

double SignFlipPermutationP(const std::vector<double>& differences,
                            uint64_t seed, int draws, Tail tail) {
  std::vector<double> d;
  for (double x : differences) {
    if (std::abs(x) > 1e-12) {
      d.push_back(x);
    }
  }
  if (d.empty()) {
    return 1.0;
  }
  double observed = 0.0;
  for (double x : d) {
    observed += x;
  }
  // A sum at least as extreme as the observed one (ties count).
  const bool below = tail == Tail::kBelow;
  const double bound = below ? observed + 1e-9 : std::abs(observed) - 1e-9;
  auto as_extreme = [&](double sum) {
    return below ? sum <= bound : std::abs(sum) >= bound;
  };
  auto extreme = [&](auto sign_of) {
    double s = 0.0;
    for (size_t i = 0; i < d.size(); ++i) {
      s += sign_of(i) ? d[i] : -d[i];
    }
    return as_extreme(s);
  };
  constexpr size_t kExactUpTo = 16;
  if (d.size() <= kExactUpTo) {
    const uint32_t patterns = 1u << d.size();
    int hits = 0;
    for (uint32_t m = 0; m < patterns; ++m) {
      hits += extreme([m](size_t i) { return (m >> i) & 1u; });
    }
    return static_cast<double>(hits) / patterns;
  }
  // One random bit a sign, 64 from each draw of the stream.
  Rng rng(seed);
  int hits = 0;
  for (int k = 0; k < draws; ++k) {
    uint64_t bits = 0;
    double sum = 0.0;
    for (size_t i = 0; i < d.size(); ++i) {
      if (i % 64 == 0) {
        bits = rng.NextU64();
      }
      sum += (bits >> (i % 64)) & 1u ? d[i] : -d[i];
    }
    hits += as_extreme(sum);
  }
  return (1.0 + hits) / (1.0 + draws);
}

}  // namespace povbench
