#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/report.h"

namespace povbench {

// How many start/goal pairs a comparison of two planners' success rates
// needs (docs/power.md). For planners A and B on the pairs both ran, p_A(i)
// and p_B(i) are the successes over the trials of each on pair i (every
// episode of one scenario, pair and planner is a trial; K trials a pair, 1
// in a report without repeats); d_i = p_A(i) - p_B(i). The paired normal
// approximation gives n = ceil(((z_{1-alpha/2} + z_power) s_d / effect)^2),
// s_d the sample sd of the d_i and the effect the observed |mean(d)| or the
// one asked for.

// The standard normal quantile: the x with Phi(x) = p, for p in (0, 1).
double NormalQuantile(double p);

// ceil(((z_{1-alpha/2} + z_power) sd / effect)^2) for effect > 0, sd > 0,
// alpha in (0, 1) and power in (alpha / 2, 1). A double: a tiny effect can
// need more pairs than an int holds.
double PairsNeeded(double effect, double sd, double alpha, double power);

struct PowerOptions {
  double alpha = 0.05;  // Two-sided.
  double power = 0.80;
  std::optional<double> effect;  // Absent: the observed difference.
};

// Why a comparison has no pair count.
enum class PowerGap {
  kNone,
  kTooFewPairs,  // Fewer than 2 pairs both ran: no sample sd.
  kNoEffect,     // The effect used is 0.
  kNoVariance,   // s_d = 0: every pair differs by the same amount.
};

// One group (a scenario, or "all") and two planners.
struct PowerRow {
  std::string scenario;
  std::string a;
  std::string b;
  int pairs = 0;  // Pairs both ran.
  int k_min = 0;  // Trials a pair, over both planners' pairs both ran.
  int k_max = 0;
  double observed = 0.0;  // mean(d), a - b.
  double sd = 0.0;        // s_d.
  double effect = 0.0;    // The effect used.
  std::optional<double> needed;
  PowerGap gap = PowerGap::kNone;

  bool enough() const { return needed && pairs >= *needed; }
};

// Every group (each scenario, then "all" when the report has more than
// one) and every two planners present in it, in the report's order (as
// the paired tests of the summary).
std::vector<PowerRow> PowerAnalysis(const Report& report,
                                    const PowerOptions& options);

enum class PowerFormat { kMarkdown, kCsv, kJson };

// The rows as a Markdown table (with the method above it and the reasons
// for a missing count below), CSV (a `note` column with the reason) or
// JSON (docs/power.md).
std::string FormatPower(const std::vector<PowerRow>& rows,
                        const PowerOptions& options, PowerFormat format);

// The reason for a gap, in words; empty for kNone.
std::string PowerGapText(PowerGap gap);

}  // namespace povbench
