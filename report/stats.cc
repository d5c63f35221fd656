#include "report/stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace povbench {

std::pair<double, double> WilsonInterval(int k, int n, double z) {
  if (n <= 0) {
    return {0.0, 1.0};
  }
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half =
      z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At k = 0 and k = n the bounds are exactly 0 and 1, but centre - half
  // rounds to a hair above 0 and centre + half to 0.9999999999999999:
  // an interval must contain its estimate.
  return {std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

double McNemarExactP(int b, int c) {
  const int n = b + c;
  if (n == 0) {
    return 1.0;
  }
  // P(X <= min(b, c)) for X ~ Binomial(n, 1/2), in logs for large n.
  const int k = std::min(b, c);
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) -
                     std::lgamma(n - i + 1.0) - n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

namespace {

// Average ranks of |d| (ties share the mean of their ranks); `tie_term`
// receives the sum of t^3 - t over tie groups of size t.
std::vector<double> AbsoluteRanks(const std::vector<double>& d,
                                  double* tie_term) {
  std::vector<size_t> order(d.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::abs(d[a]) < std::abs(d[b]);
  });
  std::vector<double> rank(d.size());
  *tie_term = 0.0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() &&
           std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) {
      ++j;
    }
    const double average = 0.5 * (i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) {
      rank[order[k]] = average;
    }
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) {
      *tie_term += t * t * t - t;
    }
    i = j + 1;
  }
  return rank;
}

// The exact two-sided p of W+ without ties: the share of the 2^n sign
// assignments of ranks {1..n} whose sum is as extreme.
double ExactWilcoxonP(int n, double w_plus) {
  const double total = n * (n + 1) / 2.0;
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> count(max_sum + 1, 0.0);
  count[0] = 1.0;
  for (int rk = 1; rk <= n; ++rk) {
    for (int s = max_sum; s >= rk; --s) {
      count[s] += count[s - rk];
    }
  }
  const double all = std::pow(2.0, n);
  const int w = static_cast<int>(std::lround(std::min(w_plus, total - w_plus)));
  double tail = 0.0;
  for (int s = 0; s <= w; ++s) {
    tail += count[s];
  }
  return std::min(1.0, 2.0 * tail / all);
}

}  // namespace

WilcoxonResult WilcoxonSignedRank(const std::vector<double>& differences) {
  std::vector<double> d;
  for (double x : differences) {
    if (x != 0.0) {
      d.push_back(x);
    }
  }
  WilcoxonResult r;
  r.n = static_cast<int>(d.size());
  if (r.n == 0) {
    return r;
  }
  double tie_term = 0.0;
  const std::vector<double> rank = AbsoluteRanks(d, &tie_term);
  for (size_t i = 0; i < d.size(); ++i) {
    if (d[i] > 0.0) {
      r.w_plus += rank[i];
    }
  }
  const int n = r.n;
  if (tie_term == 0.0 && n <= 60) {
    r.p = ExactWilcoxonP(n, r.w_plus);
    r.exact = true;
    return r;
  }
  // Normal approximation with the tie correction and continuity.
  const double mean = n * (n + 1) / 4.0;
  const double variance =
      n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  if (variance <= 0.0) {
    return r;
  }
  const double deviation = std::abs(r.w_plus - mean) - 0.5;
  const double z = std::max(deviation, 0.0) / std::sqrt(variance);
  r.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
  return r;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * (values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(position));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - lo) * (values[hi] - values[lo]);
}

std::vector<double> AdjustPValues(const std::vector<double>& p,
                                  PAdjustment adjustment) {
  if (adjustment == PAdjustment::kNone) {
    return p;
  }
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return p[a] < p[b]; });
  std::vector<double> out(p.size());
  double running = 0.0;  // The step-down maximum keeps them monotone.
  const size_t m = p.size();
  for (size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, (m - j) * p[order[j]]));
    out[order[j]] = running;
  }
  return out;
}

}  // namespace povbench
