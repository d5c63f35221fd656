// Statistics against published worked examples.
#include "report/stats.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace povbench {
namespace {

TEST(Wilson, ContainsItsEstimateAtTheExtremes) {
  // All successes: the upper bound is exactly 1 (the Wilson bound is
  // (p + z^2/2n + z sqrt(z^2/4n^2)) / (1 + z^2/n) = 1 at p = 1); none: the
  // lower is exactly 0. Every interval contains k / n.
  for (int n : {1, 2, 3, 5, 10, 20, 37, 100, 1000, 100000}) {
    const auto [lo1, hi1] = WilsonInterval(n, n);
    EXPECT_EQ(hi1, 1.0) << n;
    EXPECT_LT(lo1, 1.0) << n;
    const auto [lo0, hi0] = WilsonInterval(0, n);
    EXPECT_EQ(lo0, 0.0) << n;
    EXPECT_GT(hi0, 0.0) << n;
    for (int k = 0; k <= n; k += std::max(1, n / 7)) {
      const auto [lo, hi] = WilsonInterval(k, n);
      const double p = static_cast<double>(k) / n;
      EXPECT_LE(lo, p) << k << "/" << n;
      EXPECT_GE(hi, p) << k << "/" << n;
    }
  }
}

TEST(Wilson, NewcombeWorkedExamples) {
  // Newcombe (1998), Statistics in Medicine 17:857-872, Table I, method 3
  // (the Wilson score interval without continuity correction).
  struct Case {
    int k, n;
    double lo, hi;
  };
  for (const Case& c :
       {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const auto [lo, hi] = WilsonInterval(c.k, c.n);
    EXPECT_NEAR(lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
  const auto [lo, hi] = WilsonInterval(0, 0);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 1.0);
  // Symmetry: k/n and (n-k)/n mirror each other.
  const auto a = WilsonInterval(3, 20);
  const auto b = WilsonInterval(17, 20);
  EXPECT_NEAR(a.first, 1.0 - b.second, 1e-12);
}

TEST(McNemar, ArmitageBerryExample) {
  // Armitage and Berry (1994), p. 127, as worked in the StatsDirect manual:
  // two culture media on 50 sputum specimens, 12 grew on A only and 2 on B
  // only; the exact two-sided P is 0.0129.
  EXPECT_NEAR(McNemarExactP(12, 2), 0.0129, 5e-5);
  EXPECT_NEAR(McNemarExactP(2, 12), 0.0129, 5e-5);
  // By hand: 1 vs 7 discordant pairs, 2 (1 + 8) / 2^8.
  EXPECT_NEAR(McNemarExactP(1, 7), 18.0 / 256.0, 1e-12);
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);
  EXPECT_EQ(McNemarExactP(5, 5), 1.0);
}

TEST(Wilcoxon, HollanderWolfeDepressionExample) {
  // Hollander and Wolfe (1973), p. 29 (the example of R's wilcox.test):
  // Hamilton depression scores before (x) and after (y) a tranquilliser;
  // V = 40, one-sided p = 0.01953, so two-sided 0.03906.
  const double x[] = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const double y[] = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  std::vector<double> d;
  for (int i = 0; i < 9; ++i) {
    d.push_back(x[i] - y[i]);
  }
  const WilcoxonResult r = WilcoxonSignedRank(d);
  EXPECT_DOUBLE_EQ(r.w_plus, 40.0);
  EXPECT_EQ(r.n, 9);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p, 0.0390625, 1e-9);
}

TEST(Wilcoxon, TiesUseTheNormalApproximation) {
  // |d| = 1, 1, 2, 3: ranks 1.5, 1.5, 3, 4; W+ = 1.5 + 3 + 4 = 8.5 of 10.
  // Variance 4 * 5 * 9 / 24 - (8 - 2) / 48 = 7.375; z = (8.5 - 5 - 0.5) /
  // sqrt(7.375).
  const WilcoxonResult r = WilcoxonSignedRank({1.0, -1.0, 2.0, 3.0, 0.0});
  EXPECT_EQ(r.n, 4);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.w_plus, 8.5);
  EXPECT_NEAR(r.p, std::erfc(3.0 / std::sqrt(7.375) / std::sqrt(2.0)), 1e-12);
  EXPECT_EQ(WilcoxonSignedRank({0.0, 0.0}).p, 1.0);
}

TEST(Quantile, Interpolates) {
  EXPECT_DOUBLE_EQ(Quantile({3, 1, 2, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({3, 1, 2, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Quantile({5}, 0.95), 5.0);
  EXPECT_DOUBLE_EQ(Quantile({}, 0.5), 0.0);
}

// The example of Holm's method on Wikipedia (p = 0.01, 0.04, 0.03, 0.005 at
// alpha 0.05: only the first and last rejected), adjusted by hand: sorted,
// 4 x 0.005 = 0.02, 3 x 0.01 = 0.03, 2 x 0.03 = 0.06, 1 x 0.04 = 0.04
// raised to the running maximum 0.06; R's p.adjust(p, "holm") agrees.
TEST(Holm, AdjustsTheTextbookExampleInItsGivenOrder) {
  const std::vector<double> adjusted =
      AdjustPValues({0.01, 0.04, 0.03, 0.005}, PAdjustment::kHolm);
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.02);
}

TEST(Holm, CapsAtOneKeepsTiesAndLeavesOneTestAlone) {
  // 2 x 0.6 = 1.2 is capped at 1; the larger p is raised to it.
  EXPECT_EQ(AdjustPValues({0.6, 0.9}, PAdjustment::kHolm),
            (std::vector<double>{1.0, 1.0}));
  // Tied smallest: 3 x 0.02 and 2 x 0.02 (raised to 0.06); 0.5 alone.
  const std::vector<double> tied =
      AdjustPValues({0.02, 0.5, 0.02}, PAdjustment::kHolm);
  EXPECT_DOUBLE_EQ(tied[0], 0.06);
  EXPECT_DOUBLE_EQ(tied[1], 0.5);
  EXPECT_DOUBLE_EQ(tied[2], 0.06);
  EXPECT_EQ(AdjustPValues({0.02}, PAdjustment::kHolm),
            (std::vector<double>{0.02}));
  EXPECT_TRUE(AdjustPValues({}, PAdjustment::kHolm).empty());
  EXPECT_EQ(AdjustPValues({0.01, 0.04}, PAdjustment::kNone),
            (std::vector<double>{0.01, 0.04}));
}

}  // namespace
}  // namespace povbench
