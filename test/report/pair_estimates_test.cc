// Pair-level estimates on hand-made trials.
#include "report/pair_estimates.h"

#include <tuple>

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

// One-sided, below: the share of the 2^n patterns whose sum is at most the
// observed one.
TEST(SignFlipPermutation, OneSidedBelowByHand) {
  // {-1, -1, -1}: only the all-negative pattern of 8 is as low.
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({-1, -1, -1}, 0, 0, Tail::kBelow),
                   1.0 / 8.0);
  // Positive differences: every pattern is as low or lower.
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({1, 1, 1}, 0, 0, Tail::kBelow), 1.0);
  // {-3, 1}: sums -2 (observed), -4, 4, 2: two of four are <= -2.
  EXPECT_DOUBLE_EQ(SignFlipPermutationP({-3, 1}, 0, 0, Tail::kBelow), 0.5);
}

TEST(SignFlipPermutation, MonteCarloBeyondSixteenMatchesTheExactTail) {
  // 20 equal positive differences: exact p = 2 / 2^20, so every random
  // pattern but the all-positive and all-negative ones is less extreme.
  const std::vector<double> d(20, 0.25);
  const double p = SignFlipPermutationP(d, 5, 10000);
  EXPECT_LT(p, 5.0 / 10001.0);
  EXPECT_GE(p, 1.0 / 10001.0);
  // Half positive, half negative: the observed mean is 0, every pattern is
  // as extreme, so p is 1 (up to the +1 of the estimator).
  std::vector<double> balanced(20, 0.25);
  for (size_t i = 0; i < 10; ++i) {
    balanced[i] = -0.25;
  }
  EXPECT_DOUBLE_EQ(SignFlipPermutationP(balanced, 5, 10000), 1.0);
  // 14 of 20 equal differences positive: a pattern is as extreme exactly
  // when at least 14 or at most 6 signs are positive, P = 2 P(Bin(20, 1/2)
  // >= 14) = 2 * 60460 / 2^20 = 0.1153 (the C(20, k) for k = 14..20 sum to
  // 60460); the estimate is within four binomial sd of 10000 draws.
  std::vector<double> skewed(20, 0.25);
  for (size_t i = 0; i < 6; ++i) {
    skewed[i] = -0.25;
  }
  EXPECT_NEAR(SignFlipPermutationP(skewed, 11, 10000), 2.0 * 60460 / 1048576,
              0.0128);
}

}  // namespace
}  // namespace povbench

namespace povbench {
namespace {

EpisodeResult PathTrial(const std::string& planner, int pair, int repeat,
                        double path) {
  EpisodeResult e;
  e.scenario = "s";
  e.pair = pair;
  e.repeat = repeat;
  e.planner = planner;
  e.outcome = path > 0.0 ? Outcome::kSuccess : Outcome::kTimeout;
  e.path_length_m = path > 0.0 ? path : 3.0;
  return e;
}

TEST(PairEstimates, PathLengthIsComparedOnThePairs) {
  // Two trials a pair (a path of 0: that trial failed). Per pair, the mean
  // path over the trials completed: pair 0: a (10 + 12) / 2 = 11, b 13:
  // -2; pair 1: a 9, b 10: -1; pair 2: a never completes, left out; pair
  // 3: a 20, b 19.5: +0.5. Mean difference -2.5 / 3. The exact sign-flip
  // test over the 8 patterns of (2, 1, 0.5): |sum| >= 2.5 for +-3.5 and
  // +-2.5, 4 of 8: p = 0.5.
  Report r;
  for (const auto& [pair, a0, a1, b0, b1] :
       std::vector<std::tuple<int, double, double, double, double>>{
           {0, 10, 12, 13, 0},
           {1, 9, 0, 10, 10},
           {2, 0, 0, 8, 8},
           {3, 20, 20, 19.5, 19.5}}) {
    r.episodes.push_back(PathTrial("a", pair, 0, a0));
    r.episodes.push_back(PathTrial("a", pair, 1, a1));
    r.episodes.push_back(PathTrial("b", pair, 0, b0));
    r.episodes.push_back(PathTrial("b", pair, 1, b1));
  }
  Summarize(&r);
  const Comparison* c = nullptr;
  for (const Comparison& x : r.comparisons) {
    if (x.scenario == "s" && x.a == "a" && x.b == "b") {
      c = &x;
    }
  }
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->repeats, 2);
  EXPECT_EQ(c->path_pairs, 3);
  EXPECT_DOUBLE_EQ(c->pair_path_diff_m, -2.5 / 3.0);
  EXPECT_DOUBLE_EQ(c->pair_path_permutation_p, 0.5);
}

}  // namespace
}  // namespace povbench
