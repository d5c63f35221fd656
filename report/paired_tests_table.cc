// The paired tests between the planners of each scenario.
#include <optional>
#include <vector>

#include "common/fixed_text.h"
#include "report/comparison_tables.h"
#include "report/stats.h"

namespace povbench {

namespace {

std::string PValue(double p) {
  if (p < 0.001) {
    return "<0.001";
  }
  return Fixed(p, 3);
}

std::vector<TableColumn> Header(bool repeats, PAdjustment adjustment) {
  // An adjusted p value says so in its header, wherever the table goes.
  const std::string p = adjustment == PAdjustment::kHolm ? " p (Holm)" : " p";
  std::vector<std::string> names = {
      "Scenario",          "A vs B",      repeats ? "Trials" : "Pairs",
      "A only / B only",   "McNemar" + p, "Both done",
      "Path A-B median m", "Wilcoxon" + p};
  if (repeats) {
    names.insert(names.end(), {"Pair success A-B", "Permutation" + p,
                               "Pair path A-B m", "Path permutation" + p});
  }
  std::vector<TableColumn> header;
  for (size_t i = 0; i < names.size(); ++i) {
    header.push_back({names[i], i >= 2});  // All but the two names.
  }
  return header;
}

// A comparison's four p values, absent where the test was not run (no
// pair both completed): each is one family of tests across the table.
struct PValues {
  std::optional<double> mcnemar, wilcoxon, permutation, path_permutation;
};

PValues PValuesOf(const Comparison& c) {
  PValues p{.mcnemar = c.mcnemar_p, .permutation = c.permutation_p};
  if (c.n_common > 0) {
    p.wilcoxon = c.wilcoxon_p;
  }
  if (c.path_pairs > 0) {
    p.path_permutation = c.pair_path_permutation_p;
  }
  return p;
}

// Each family (one member of PValues over every row) adjusted on its own.
std::vector<PValues> AdjustedPValues(const Report& report,
                                     PAdjustment adjustment) {
  std::vector<PValues> rows;
  for (const Comparison& c : report.comparisons) {
    rows.push_back(PValuesOf(c));
  }
  for (std::optional<double> PValues::*member :
       {&PValues::mcnemar, &PValues::wilcoxon, &PValues::permutation,
        &PValues::path_permutation}) {
    std::vector<double> family;
    for (const PValues& r : rows) {
      if (r.*member) {
        family.push_back(*(r.*member));
      }
    }
    family = AdjustPValues(family, adjustment);
    size_t next = 0;
    for (PValues& r : rows) {
      if (r.*member) {
        r.*member = family[next++];
      }
    }
  }
  return rows;
}

std::string PCell(const std::optional<double>& p) {
  return p ? PValue(*p) : "-";
}

TableRow Row(const Comparison& c, const PValues& p, bool repeats) {
  TableRow row = {{c.scenario},
                  {c.a + " vs " + c.b},
                  {std::to_string(c.n_pairs)},
                  {std::to_string(c.a_only) + " / " + std::to_string(c.b_only)},
                  {PCell(p.mcnemar)},
                  {std::to_string(c.n_common)},
                  {c.n_common > 0 ? Fixed(c.path_median_diff_m, 2) : "-"},
                  {PCell(p.wilcoxon)}};
  if (repeats) {
    row.push_back({Fixed(c.pair_success_diff, 3) + " (" +
                   std::to_string(c.tested_pairs) + ")"});
    row.push_back({PCell(p.permutation)});
    row.push_back({c.path_pairs > 0 ? Fixed(c.pair_path_diff_m, 2) + " (" +
                                          std::to_string(c.path_pairs) + ")"
                                    : "-"});
    row.push_back({PCell(p.path_permutation)});
  }
  return row;
}

}  // namespace

bool ComparesRepeats(const Report& report) {
  for (const Comparison& c : report.comparisons) {
    if (c.repeats > 1) {
      return true;
    }
  }
  return false;
}

// With repeats the counts are of trials, and the test of record is the
// pair-level one in the last columns.
TableModel PairedTestsTable(const Report& report, PAdjustment adjustment) {
  const bool repeats = ComparesRepeats(report);
  const std::vector<PValues> p = AdjustedPValues(report, adjustment);
  TableModel table;
  table.columns = Header(repeats, adjustment);
  // Nothing is bold, but the CSV keeps the `best` column of every
  // comparison table, so that one reader takes them all.
  table.bold_column = "best";
  std::string scenario;
  for (size_t i = 0; i < report.comparisons.size(); ++i) {
    const Comparison& c = report.comparisons[i];
    if (table.rows.empty() || c.scenario != scenario) {
      table.group_starts.push_back(table.rows.size());
      scenario = c.scenario;
    }
    table.rows.push_back(Row(c, p[i], repeats));
  }
  return table;
}

}  // namespace povbench
