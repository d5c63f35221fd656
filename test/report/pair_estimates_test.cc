// Pair-level estimates on hand-made trials.
#include "report/pair_estimates.h"

#include <gtest/gtest.h>

#include "report/report.h"

namespace povbench {
namespace {

// `outcomes[p]`: the successes (1) and failures (0) of pair p's trials.
std::vector<EpisodeResult> Trials(
    const std::vector<std::vector<int>>& outcomes) {
  std::vector<EpisodeResult> out;
  for (size_t p = 0; p < outcomes.size(); ++p) {
    for (size_t r = 0; r < outcomes[p].size(); ++r) {
      EpisodeResult e;
      e.scenario = "s";
      e.pair = static_cast<int>(p);
      e.repeat = static_cast<int>(r);
      e.planner = "a";
      e.outcome = outcomes[p][r] ? Outcome::kSuccess : Outcome::kTimeout;
      e.spl = outcomes[p][r] ? 0.8 : 0.0;
      out.push_back(e);
    }
  }
  return out;
}

std::vector<const EpisodeResult*> Pointers(
    const std::vector<EpisodeResult>& v) {
  std::vector<const EpisodeResult*> out;
  for (const EpisodeResult& e : v) {
    out.push_back(&e);
  }
  return out;
}

TEST(PairEstimates, SensitivityAndPairProbabilities) {
  const auto trials = Trials({{1, 1, 1, 1}, {1, 0, 1, 0}, {0, 0, 0, 0}});
  const PairEstimates est = EstimateByPair(Pointers(trials), {}, 1);
  EXPECT_EQ(est.pairs, 3);
  EXPECT_EQ(est.max_trials, 4);
  EXPECT_DOUBLE_EQ(est.sensitivity, 1.0 / 3.0);  // Only pair 1 is mixed.
  const auto p = PairSuccessProbabilities(Pointers(trials));
  EXPECT_DOUBLE_EQ(p.at(PairKey("s", 1)), 0.5);
  // Resampling pairs: a draw's rate is (4 a + 2 b) / 12 with a pairs of the
  // first kind and b of the second among 3; rates 0 (only third pairs) and
  // 1 (only first pairs) each come with probability 1/27 = 3.7 %, above
  // 2.5 %, so they are the interval's ends (74 +- 8 of 2000 draws each).
  EXPECT_DOUBLE_EQ(est.success_ci95.first, 0.0);
  EXPECT_DOUBLE_EQ(est.success_ci95.second, 1.0);
}

TEST(PairEstimates, IdenticalPairsGiveAPointInterval) {
  const auto trials = Trials({{1, 0}, {1, 0}, {1, 0}, {1, 0}});
  const PairEstimates est = EstimateByPair(Pointers(trials), {}, 9);
  EXPECT_DOUBLE_EQ(est.success_ci95.first, 0.5);
  EXPECT_DOUBLE_EQ(est.success_ci95.second, 0.5);
  EXPECT_DOUBLE_EQ(est.metric_ci95.at("spl").first, 0.4);
  EXPECT_DOUBLE_EQ(est.sensitivity, 1.0);
}

// Exact sign-flip p-values, counted by hand: with n non-zero differences
// of equal size only the two all-same-sign patterns of 2^n are as extreme.
TEST(SignFlipPermutation, ExactByHand) {
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({1, 1, 1}, 0), 2.0 / 8.0);
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({0.5, 0.5, 0.5, 0.5, 0.5, 0, 0}, 0),
                   2.0 / 32.0);
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({0, 0}, 0), 1.0);
  // {1, 1, -1}: |sum| = 1; patterns with |sum| >= 1: all 8 (sums are odd).
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({1, 1, -1}, 0), 1.0);
  // {3, 1}: |sum| 4 from (+,+) and (-,-): 2 of 4.
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({3, 1}, 0), 0.5);
}

TEST(SignFlipPermutation, MonteCarloBeyondSixteenMatchesTheExactTail) {
  // 20 equal positive differences: exact p = 2 / 2^20, so every random
  // pattern but the all-positive and all-negative ones is less extreme.
  const std::vector<double> d(20, 0.25);
  const double p = SignFlipPermutationP(d, 5, 20000);
  EXPECT_LT(p, 5.0 / 20001.0);
  EXPECT_GE(p, 1.0 / 20001.0);
}

}  // namespace
}  // namespace povbench
