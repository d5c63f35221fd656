#pragma once

#include <utility>
#include <vector>

namespace povbench {

// Wilson's score interval for a binomial proportion k / n at 95 %
// (z = 1.959964); [0, 1] when n = 0.
std::pair<double, double> WilsonInterval(int successes, int n,
                                         double z = 1.959963984540054);

// McNemar's exact test on paired binary outcomes: `b` pairs where only the
// first succeeded, `c` where only the second did. Two-sided p-value of the
// binomial test of b against Binomial(b + c, 1/2); 1 when b + c = 0.
double McNemarExactP(int b, int c);

// Wilcoxon's signed-rank test on paired differences (zeros dropped, ties
// given average ranks). Two-sided p-value: exact from the null distribution
// of W+ when there are no ties among the |differences| and n <= 60;
// otherwise the normal approximation with tie and continuity corrections.
// 1 when no difference is non-zero.
struct WilcoxonResult {
  double w_plus = 0.0;  // Sum of the ranks of positive differences.
  int n = 0;            // Non-zero differences.
  double p = 1.0;
  bool exact = false;
};
WilcoxonResult WilcoxonSignedRank(const std::vector<double>& differences);

// How the p values of a family of tests are shown: as computed, or
// adjusted by Holm's step-down method (Holm 1979), which keeps the chance
// of any false rejection in the family at most alpha (where raw p values
// of 50 tests at 0.05 would reject 2.5 true nulls on average).
enum class PAdjustment { kNone, kHolm };

// The p values of one family, adjusted (in their given order): Holm's
// p_(i) = max over j <= i of min(1, (m - j + 1) p_(j)), p_(1) the smallest
// of the m; unchanged with kNone.
std::vector<double> AdjustPValues(const std::vector<double>& p,
                                  PAdjustment adjustment);

// Linear-interpolated quantile q in [0, 1] of unsorted data; 0 if empty.
double Quantile(std::vector<double> values, double q);

}  // namespace povbench
