#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "report/episode_result.h"

namespace povbench {

// Estimates that treat the start/goal pair as the unit, for reports whose
// pairs ran K trials each (repeats): trials of one pair are not
// independent draws, pairs are.
struct PairEstimates {
  int pairs = 0;       // Distinct pairs.
  int max_trials = 0;  // K: the most trials any pair has.
  // Share of the pairs whose trials did not all end alike (success or not):
  // how often a millimetre changes the outcome.
  double sensitivity = 0.0;
  // 95 % percentile intervals of a cluster bootstrap over pairs (pairs drawn
  // with replacement, each with all its trials; kBootstrapDraws draws from
  // `seed`): success rate, and each of `metrics` by its summary key.
  std::pair<double, double> success_ci95{0.0, 1.0};
  std::map<std::string, std::pair<double, double>, std::less<>> metric_ci95;
};

inline constexpr int kBootstrapDraws = 2000;

// `common_trials`: TrialKey()s every planner completed (for the metrics
// pooled over common successes). Metrics: SPL, path length (common) and
// time to goal.
PairEstimates EstimateByPair(const std::vector<const EpisodeResult*>& episodes,
                             const std::set<std::string>& common_trials,
                             uint64_t seed);

// K: the most trials any pair has (0 without episodes).
int MostTrialsPerPair(const std::vector<const EpisodeResult*>& episodes);

// Each pair's success probability (successes / trials) by PairKey().
std::map<std::string, double> PairSuccessProbabilities(
    const std::vector<const EpisodeResult*>& episodes);

// Each pair's mean path length over its successful trials, by PairKey(),
// for the pairs with at least one success.
std::map<std::string, double> PairMeanPathOfSuccesses(
    const std::vector<const EpisodeResult*>& episodes);

// A paired sign-flip permutation test on per-pair differences: the share
// of random sign patterns whose sum is at least as extreme as the
// observed one, two-sided (|sum| at least as large) or kBelow (sum at
// most as large: the alternative that the differences are negative);
// exact over every pattern up to 16 non-zero differences, else `draws`
// random patterns from `seed` (p = (1 + hits) / (1 + draws)). 1 when every
// difference is 0.
enum class Tail { kTwoSided, kBelow };
double SignFlipPermutationP(const std::vector<double>& differences,
                            uint64_t seed, int draws = 10000,
                            Tail tail = Tail::kTwoSided);

}  // namespace povbench
