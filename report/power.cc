#include "report/power.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/fixed_text.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

// Phi(x) = erfc(-x / sqrt 2) / 2, with full relative precision for x <= 0.
double LowerTail(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

}  // namespace

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument("NormalQuantile: p outside (0, 1)");
  }
  if (p == 0.5) {
    return 0.0;
  }
  if (p > 0.5) {
    return -NormalQuantile(1.0 - p);  // 1 - p is exact for p > 0.5.
  }
  // Bisection on [-40, 0], where Phi rises from below the smallest double
  // to 1/2, down to adjacent doubles: as exact as std::erfc.
  double lo = -40.0;
  double hi = 0.0;
  for (double mid = 0.5 * (lo + hi); mid > lo && mid < hi;
       mid = 0.5 * (lo + hi)) {
    (LowerTail(mid) < p ? lo : hi) = mid;
  }
  return hi;
}

double PairsNeeded(double effect, double sd, double alpha, double power) {
  // Upper-tail arguments, so that a tiny alpha does not round 1 - alpha / 2
  // to 1.
  const double z = -NormalQuantile(alpha / 2.0) - NormalQuantile(1.0 - power);
  const double root = z * sd / effect;
  return std::ceil(root * root);
}

std::string PowerGapText(PowerGap gap) {
  switch (gap) {
    case PowerGap::kNone:
      return "";
    case PowerGap::kTooFewPairs:
      return "fewer than 2 pairs both ran: no sample sd of the differences";
    case PowerGap::kNoEffect:
      return "no difference observed (effect 0): give --effect D to size a "
             "study for a difference D";
    case PowerGap::kNoVariance:
      return "s_d = 0: every pair differs by the same amount, so the normal "
             "approximation has no spread to scale the pair count by";
  }
  return "";
}

namespace {

// Differences below this are rounding, not success rates (those differ by
// at least 1 / (K * pairs)).
constexpr double kTiny = 1e-12;

struct Trials {
  int successes = 0;
  int trials = 0;
  double rate() const { return static_cast<double>(successes) / trials; }
};

// A group's trials by planner, then by pair key.
using TrialsByPlanner = std::map<std::string, std::map<std::string, Trials>>;

// Every episode of a (scenario, pair, planner) is one trial of that pair.
std::map<std::string, TrialsByPlanner> CountTrials(const Report& report) {
  std::map<std::string, TrialsByPlanner> by;  // Scenario or "all".
  for (const EpisodeResult& e : report.episodes) {
    for (const std::string& group : {e.scenario, std::string("all")}) {
      Trials& t = by[group][e.planner][PairKey(e)];
      ++t.trials;
      t.successes += e.success();
    }
  }
  return by;
}

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) {
    sum += x;
  }
  return v.empty() ? 0.0 : sum / v.size();
}

// The sample sd (n - 1); 0 for fewer than two values.
double SampleSd(const std::vector<double>& v) {
  if (v.size() < 2) {
    return 0.0;
  }
  const double mean = Mean(v);
  double squares = 0.0;
  for (double x : v) {
    squares += (x - mean) * (x - mean);
  }
  return std::sqrt(squares / (v.size() - 1));
}

PowerGap Gap(const PowerRow& row) {
  if (row.pairs < 2) {
    return PowerGap::kTooFewPairs;
  }
  if (row.effect <= kTiny) {
    return PowerGap::kNoEffect;
  }
  if (row.sd <= kTiny) {
    return PowerGap::kNoVariance;
  }
  return PowerGap::kNone;
}

// The differences d_i over the pairs both ran, and K's range over them.
std::vector<double> Differences(const std::map<std::string, Trials>& of_a,
                                const std::map<std::string, Trials>& of_b,
                                PowerRow* row) {
  std::vector<double> d;
  for (const auto& [pair, ta] : of_a) {
    const auto it = of_b.find(pair);
    if (it == of_b.end()) {
      continue;
    }
    const Trials& tb = it->second;
    d.push_back(ta.rate() - tb.rate());
    const int lo = std::min(ta.trials, tb.trials);
    const int hi = std::max(ta.trials, tb.trials);
    row->k_min = d.size() == 1 ? lo : std::min(row->k_min, lo);
    row->k_max = std::max(row->k_max, hi);
  }
  return d;
}

PowerRow Compare(const std::string& group, const std::string& a,
                 const std::string& b, const TrialsByPlanner& trials,
                 const PowerOptions& options) {
  PowerRow row;
  row.scenario = group;
  row.a = a;
  row.b = b;
  const std::vector<double> d = Differences(trials.at(a), trials.at(b), &row);
  row.pairs = static_cast<int>(d.size());
  row.observed = Mean(d);
  row.sd = SampleSd(d);
  row.effect = options.effect.value_or(std::abs(row.observed));
  row.gap = Gap(row);
  if (row.gap == PowerGap::kNone) {
    row.needed = PairsNeeded(row.effect, row.sd, options.alpha, options.power);
  }
  return row;
}

}  // namespace

std::vector<PowerRow> PowerAnalysis(const Report& report,
                                    const PowerOptions& options) {
  std::vector<std::string> groups =
      ReportOrder(report, "scenarios", &EpisodeResult::scenario);
  const std::vector<std::string> planners =
      ReportOrder(report, "planners", &EpisodeResult::planner);
  if (groups.size() > 1) {
    groups.push_back("all");
  }
  const std::map<std::string, TrialsByPlanner> by = CountTrials(report);
  std::vector<PowerRow> rows;
  for (const std::string& group : groups) {
    const auto it = by.find(group);
    if (it == by.end()) {
      continue;  // Named in context.order, never run.
    }
    const TrialsByPlanner& trials = it->second;
    for (size_t i = 0; i < planners.size(); ++i) {
      for (size_t j = i + 1; j < planners.size(); ++j) {
        if (trials.count(planners[i]) && trials.count(planners[j])) {
          rows.push_back(
              Compare(group, planners[i], planners[j], trials, options));
        }
      }
    }
  }
  return rows;
}

namespace {

// The columns of both tables; the CSV adds a `note`.
std::vector<TableColumn> Columns() {
  return {{"Scenario", false}, {"A vs B", false},      {"Pairs now", true},
          {"K", true},         {"Observed A-B", true}, {"s_d", true},
          {"Effect", true},    {"Pairs needed", true}, {"Verdict", false}};
}

std::string KText(const PowerRow& row) {
  return row.k_min == row.k_max
             ? std::to_string(row.k_min)
             : std::to_string(row.k_min) + "-" + std::to_string(row.k_max);
}

std::string Verdict(const PowerRow& row) {
  if (!row.needed) {
    return "-";
  }
  if (row.enough()) {
    return "enough";
  }
  return Fixed(*row.needed - row.pairs, 0) + " more";
}

// The cells of a row; `needed` stands for the pairs-needed cell.
TableRow Cells(const PowerRow& row, const std::string& needed) {
  return {{row.scenario},
          {row.a + " vs " + row.b},
          {std::to_string(row.pairs)},
          {KText(row)},
          {Fixed(row.observed, 3)},
          {row.pairs >= 2 ? Fixed(row.sd, 3) : "-"},
          {Fixed(row.effect, 3)},
          {needed},
          {Verdict(row)}};
}

// A setting as people write it: 0.05, 0.8, 0.001.
std::string Short(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string Method(const PowerOptions& options) {
  return "Start/goal pairs needed to detect the difference in success rate "
         "(A - B) at power " +
         Short(options.power) + " and two-sided alpha " + Short(options.alpha) +
         ": n = ceil(((z_{1-alpha/2} + z_power) * s_d / effect)^2), s_d the "
         "sample sd over the pairs both ran of the difference in per-pair "
         "success rate at K trials a pair (paired normal approximation); "
         "effect: " +
         (options.effect ? "D = " + Short(*options.effect)
                         : std::string("the observed |A - B|")) +
         ".";
}

// The Markdown table gives a missing count a footnote, [1], [2], ... in
// order of first use, with the reasons below the table.
std::string Markdown(const std::vector<PowerRow>& rows,
                     const PowerOptions& options) {
  TableModel table;
  table.columns = Columns();
  std::vector<PowerGap> notes;
  for (const PowerRow& row : rows) {
    std::string needed = row.needed ? Fixed(*row.needed, 0) : "";
    if (!row.needed) {
      auto it = std::find(notes.begin(), notes.end(), row.gap);
      if (it == notes.end()) {
        it = notes.insert(notes.end(), row.gap);
      }
      needed = "- [" + std::to_string(it - notes.begin() + 1) + "]";
    }
    table.rows.push_back(Cells(row, needed));
  }
  std::ostringstream out;
  out << Method(options) << "\n\n" << WriteMarkdownTable(table);
  for (size_t i = 0; i < notes.size(); ++i) {
    out << (i == 0 ? "\n" : "") << "- [" << i + 1 << "] "
        << PowerGapText(notes[i]) << "\n";
  }
  return out.str();
}

// The CSV gives the reason for a missing count in a last column.
std::string Csv(const std::vector<PowerRow>& rows) {
  TableModel table;
  table.columns = Columns();
  table.columns.push_back({"note", false});
  for (const PowerRow& row : rows) {
    table.rows.push_back(Cells(row, row.needed ? Fixed(*row.needed, 0) : "-"));
    table.rows.back().push_back({PowerGapText(row.gap)});
  }
  return WriteCsvTable(table);
}

nlohmann::json RowJson(const PowerRow& row) {
  nlohmann::json needed = nullptr;
  if (row.needed) {
    // An integer while a double holds it exactly.
    needed = *row.needed <= 9007199254740992.0
                 ? nlohmann::json(static_cast<int64_t>(*row.needed))
                 : nlohmann::json(*row.needed);
  }
  return {{"scenario", row.scenario},
          {"a", row.a},
          {"b", row.b},
          {"pairs", row.pairs},
          {"k_min", row.k_min},
          {"k_max", row.k_max},
          {"observed_difference", row.observed},
          {"sd", row.pairs >= 2 ? nlohmann::json(row.sd) : nullptr},
          {"effect", row.effect},
          {"pairs_needed", needed},
          {"enough", row.needed ? nlohmann::json(row.enough()) : nullptr},
          {"note", row.needed ? nlohmann::json(nullptr)
                              : nlohmann::json(PowerGapText(row.gap))}};
}

std::string Json(const std::vector<PowerRow>& rows,
                 const PowerOptions& options) {
  nlohmann::json out = {
      {"alpha", options.alpha},
      {"power", options.power},
      {"effect", options.effect ? nlohmann::json(*options.effect) : nullptr},
      {"method", Method(options)},
      {"rows", nlohmann::json::array()}};
  for (const PowerRow& row : rows) {
    out["rows"].push_back(RowJson(row));
  }
  return out.dump(1) + "\n";
}

}  // namespace

std::string FormatPower(const std::vector<PowerRow>& rows,
                        const PowerOptions& options, PowerFormat format) {
  switch (format) {
    case PowerFormat::kMarkdown:
      return Markdown(rows, options);
    case PowerFormat::kCsv:
      return Csv(rows);
    case PowerFormat::kJson:
      return Json(rows, options);
  }
  return "";
}

}  // namespace povbench
