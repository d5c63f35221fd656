// Pairs needed for a comparison of success rates (report/power.h): the
// normal quantile against tables, the formula on a hand-made report with
// the numbers worked by hand, and the power of simulated studies at the
// returned pair count.
#include "report/power.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/random.h"
#include "test/test_support.h"

namespace povbench {
namespace {

// z_{0.975} + z_{0.80}, from tables (R: qnorm(0.975) + qnorm(0.8)).
constexpr double kZ975 = 1.959963984540054;
constexpr double kZ80 = 0.8416212335729143;
constexpr double kZSum = kZ975 + kZ80;  // 2.80158521811297

TEST(NormalQuantile, MatchesTables) {
  EXPECT_NEAR(NormalQuantile(0.975), kZ975, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.80), kZ80, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.995), 2.5758293035489004, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.9), 1.2815515655446004, 1e-15);
  EXPECT_NEAR(NormalQuantile(0.025), -kZ975, 1e-15);
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
  // Far tails (Python's statistics.NormalDist().inv_cdf, Wichura's AS 241).
  EXPECT_NEAR(NormalQuantile(1e-10), -6.361340902404056, 1e-14);
  EXPECT_NEAR(NormalQuantile(1e-300), -37.0470962993612, 1e-12);
}

TEST(PairsNeeded, TextbookAndByHand) {
  // An effect of half an sd at 80 % power and alpha 0.05: 31.4 -> 32 (the
  // normal-approximation sample size of every power table).
  EXPECT_EQ(PairsNeeded(0.5, 1.0, 0.05, 0.80), 32);
  // (2.8016 * 0.4 / 0.1)^2 = 125.58 -> 126.
  EXPECT_EQ(PairsNeeded(0.1, 0.4, 0.05, 0.80), 126);
  // alpha 0.01, power 0.9: (2.5758 + 1.2816)^2 = 14.88 -> 15.
  EXPECT_EQ(PairsNeeded(1.0, 1.0, 0.01, 0.90), 15);
}

void AddTrials(Report* report, const std::string& scenario, int pair,
               const std::string& planner, int successes, int trials) {
  for (int k = 0; k < trials; ++k) {
    EpisodeResult e;
    e.scenario = scenario;
    e.pair = pair;
    e.planner = planner;
    e.outcome = k < successes ? Outcome::kSuccess : Outcome::kTimeout;
    report->episodes.push_back(e);
  }
}

// Scenario s, K = 2: a succeeds 2, 2, 1, 2, 0 times on pairs 0-4, b 1, 0,
// 1, 2, 0 times; pair 5 only a ran. Scenario t, K = 1: a succeeds on pairs
// 0 and 1, b fails on both.
Report HandReport() {
  Report r;
  const int a[] = {2, 2, 1, 2, 0};
  const int b[] = {1, 0, 1, 2, 0};
  for (int pair = 0; pair < 5; ++pair) {
    AddTrials(&r, "s", pair, "a", a[pair], 2);
    AddTrials(&r, "s", pair, "b", b[pair], 2);
  }
  AddTrials(&r, "s", 5, "a", 2, 2);
  for (int pair = 0; pair < 2; ++pair) {
    AddTrials(&r, "t", pair, "a", 1, 1);
    AddTrials(&r, "t", pair, "b", 0, 1);
  }
  return r;
}

TEST(PowerAnalysis, HandMadeReportByHand) {
  const std::vector<PowerRow> rows = PowerAnalysis(HandReport(), {});
  ASSERT_EQ(rows.size(), 3u);  // s, t, all; one planner pair each.
  // s: p_a = 1, 1, .5, 1, 0 and p_b = .5, 0, .5, 1, 0, so d = .5, 1, 0, 0,
  // 0: mean 0.3, squares about it .04 + .49 + 3 * .09 = .8, s_d^2 = .8 / 4
  // = 0.2; n = 2.8016^2 * 0.2 / 0.3^2 = 17.44 -> 18.
  const PowerRow& s = rows[0];
  EXPECT_EQ(s.scenario, "s");
  EXPECT_EQ(s.a, "a");
  EXPECT_EQ(s.b, "b");
  EXPECT_EQ(s.pairs, 5);  // Not pair 5, which b did not run.
  EXPECT_EQ(s.k_min, 2);
  EXPECT_EQ(s.k_max, 2);
  EXPECT_NEAR(s.observed, 0.3, 1e-12);
  EXPECT_NEAR(s.sd, std::sqrt(0.2), 1e-12);
  EXPECT_NEAR(kZSum * kZSum * 0.2 / 0.09, 17.442, 1e-3);
  ASSERT_TRUE(s.needed);
  EXPECT_EQ(*s.needed, 18);
  EXPECT_FALSE(s.enough());
  // t: d = 1, 1: an effect of 1 but no spread.
  const PowerRow& t = rows[1];
  EXPECT_EQ(t.scenario, "t");
  EXPECT_DOUBLE_EQ(t.observed, 1.0);
  EXPECT_EQ(t.sd, 0.0);
  EXPECT_FALSE(t.needed);
  EXPECT_EQ(t.gap, PowerGap::kNoVariance);
  // all: d = .5, 1, 0, 0, 0, 1, 1: mean 0.5, six squares of .25 about it,
  // s_d^2 = 1.5 / 6 = 0.25; n = 2.8016^2 * 0.25 / 0.25 = 7.85 -> 8 > 7.
  const PowerRow& all = rows[2];
  EXPECT_EQ(all.scenario, "all");
  EXPECT_EQ(all.pairs, 7);
  EXPECT_EQ(all.k_min, 1);
  EXPECT_EQ(all.k_max, 2);
  EXPECT_NEAR(all.observed, 0.5, 1e-12);
  EXPECT_NEAR(all.sd, 0.5, 1e-12);
  ASSERT_TRUE(all.needed);
  EXPECT_EQ(*all.needed, 8);
  EXPECT_FALSE(all.enough());
}

TEST(PowerAnalysis, AGivenEffectAndTheReasonsForNoCount) {
  PowerOptions options;
  options.effect = 0.25;
  const std::vector<PowerRow> rows = PowerAnalysis(HandReport(), options);
  ASSERT_EQ(rows.size(), 3u);
  // s: 2.8016^2 * 0.2 / 0.25^2 = 25.12 -> 26.
  EXPECT_EQ(rows[0].effect, 0.25);
  EXPECT_EQ(*rows[0].needed, 26);
  EXPECT_EQ(rows[1].gap, PowerGap::kNoVariance);
  // all: 2.8016^2 * 0.25 / 0.25^2 = 31.4 -> 32.
  EXPECT_EQ(*rows[2].needed, 32);
  // The committed hand report (K = 1): d = 0, 1, -1, 0, no difference.
  const Report hand =
      ReadReport(testing::SourcePath("test/report/data/hand_report.json"));
  const std::vector<PowerRow> observed = PowerAnalysis(hand, {});
  ASSERT_EQ(observed.size(), 1u);
  EXPECT_EQ(observed[0].gap, PowerGap::kNoEffect);
  EXPECT_NEAR(observed[0].sd, std::sqrt(2.0 / 3.0), 1e-12);
  // One pair: no sample sd.
  Report one;
  AddTrials(&one, "s", 0, "a", 1, 1);
  AddTrials(&one, "s", 0, "b", 0, 1);
  EXPECT_EQ(PowerAnalysis(one, options)[0].gap, PowerGap::kTooFewPairs);
}

TEST(FormatPower, MarkdownFootnotesCsvNotesJsonNulls) {
  const std::vector<PowerRow> rows = PowerAnalysis(HandReport(), {});
  const std::string md = FormatPower(rows, {}, PowerFormat::kMarkdown);
  EXPECT_NE(md.find("| s | a vs b | 5 | 2 | 0.300 | 0.447 | 0.300 | 18 | "
                    "13 more |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| t | a vs b | 2 | 1 | 1.000 | 0.000 | 1.000 | - [1] | "
                    "- |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| all | a vs b | 7 | 1-2 | 0.500 | 0.500 | 0.500 | 8 | "
                    "1 more |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- [1] " + PowerGapText(PowerGap::kNoVariance)),
            std::string::npos)
      << md;
  const std::string csv = FormatPower(rows, {}, PowerFormat::kCsv);
  EXPECT_NE(csv.find("t,a vs b,2,1,1.000,0.000,1.000,-,-,\"s_d = 0"),
            std::string::npos)
      << csv;
  const nlohmann::json json =
      nlohmann::json::parse(FormatPower(rows, {}, PowerFormat::kJson));
  EXPECT_EQ(json["rows"][0]["pairs_needed"], 18);
  EXPECT_EQ(json["rows"][0]["enough"], false);
  EXPECT_TRUE(json["rows"][1]["pairs_needed"].is_null());
  EXPECT_EQ(json["rows"][1]["note"], PowerGapText(PowerGap::kNoVariance));
}

// The simulation: pairs of four kinds, equally likely, each with its own
// success probabilities for A and B, K = 2 trials a pair.
struct PairKind {
  double pa;
  double pb;
};
const PairKind kKinds[] = {{0.9, 0.7}, {0.6, 0.6}, {0.5, 0.2}, {0.3, 0.4}};
constexpr int kK = 2;

// The population mean of d = X_A / K - X_B / K (X ~ Binomial(K, p)).
double KindsMean() {
  double sum = 0.0;
  for (const PairKind& k : kKinds) {
    sum += k.pa - k.pb;
  }
  return sum / 4;  // (0.2 + 0 + 0.3 - 0.1) / 4 = 0.1.
}

// Its sd by the law of total variance: the spread of pa - pb over the
// kinds plus the mean binomial variance (pa (1 - pa) + pb (1 - pb)) / K;
// 0.025 + 0.205 = 0.23.
double KindsSd() {
  const double mean = KindsMean();
  double variance = 0.0;
  for (const PairKind& k : kKinds) {
    const double m = k.pa - k.pb;
    variance +=
        (m - mean) * (m - mean) + (k.pa * (1 - k.pa) + k.pb * (1 - k.pb)) / kK;
  }
  return std::sqrt(variance / 4);
}

int Successes(double p, Rng* rng) {
  int s = 0;
  for (int k = 0; k < kK; ++k) {
    s += rng->Bernoulli(p);
  }
  return s;
}

// One study of n pairs: the paired z test (mean d over its standard error
// from the sample sd) at two-sided alpha rejects "no difference".
bool StudyRejects(int n, double z_critical, Rng* rng) {
  double sum = 0.0;
  double squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const PairKind& kind = kKinds[rng->UniformInt(4)];
    const double d =
        static_cast<double>(Successes(kind.pa, rng) - Successes(kind.pb, rng)) /
        kK;
    sum += d;
    squares += d * d;
  }
  const double mean = sum / n;
  const double sd = std::sqrt((squares - n * mean * mean) / (n - 1));
  return sd > 0 && std::abs(mean) / (sd / std::sqrt(n)) > z_critical;
}

// The share of `studies` simulated studies of n pairs that reject.
double EmpiricalPower(int n, int studies, uint64_t seed) {
  Rng rng(seed);  // std::mt19937_64 with portable distributions.
  int rejections = 0;
  for (int s = 0; s < studies; ++s) {
    rejections += StudyRejects(n, kZ975, &rng);
  }
  return static_cast<double>(rejections) / studies;
}

TEST(PowerSimulation, StudiesOfTheReturnedSizeHaveThePower) {
  const double effect = KindsMean();
  const double sd = KindsSd();
  ASSERT_NEAR(effect, 0.1, 1e-12);
  ASSERT_NEAR(sd * sd, 0.23, 1e-12);
  // (2.8016 * 0.4796 / 0.1)^2 = 180.5 -> 181.
  const int n = static_cast<int>(PairsNeeded(effect, sd, 0.05, 0.80));
  EXPECT_EQ(n, 181);
  // The count of rejecting studies is Binomial(S, 0.8) for a correct n:
  // sd sqrt(0.8 * 0.2 / S) = 0.004 at S = 10000, and 4 of those allow one
  // failure in 16000 runs of other seeds. The approximation itself (a
  // normal mean, n rounded up) is off by less than one sd here: 200000
  // studies of 20 other seeds average 0.798.
  constexpr int kStudies = 10000;
  const double tolerance = 4.0 * std::sqrt(0.80 * 0.20 / kStudies);
  EXPECT_NEAR(EmpiricalPower(n, kStudies, 1), 0.80, tolerance);
  // Wrong formulas fail it: half the pairs (power 0.51), or z_{1-alpha}
  // of a one-sided test in place of z_{1-alpha/2} (143 pairs, power 0.70).
  const double half = EmpiricalPower(n / 2, kStudies, 2);
  EXPECT_GT(std::abs(half - 0.80), tolerance) << half;
  const int one_sided = static_cast<int>(PairsNeeded(effect, sd, 0.10, 0.80));
  const double low = EmpiricalPower(one_sided, kStudies, 3);
  EXPECT_GT(std::abs(low - 0.80), tolerance) << one_sided << " " << low;
}

}  // namespace
}  // namespace povbench
