// The paired tests between the planners of each scenario.
#include <vector>

#include "common/fixed_text.h"
#include "report/comparison_tables.h"

namespace povbench {

namespace {

std::string PValue(double p) {
  if (p < 0.001) {
    return "<0.001";
  }
  return Fixed(p, 3);
}

std::vector<TableColumn> Header(bool repeats) {
  std::vector<std::string> names = {
      "Scenario",  "A vs B",    repeats ? "Trials" : "Pairs", "A only / B only",
      "McNemar p", "Both done", "Path A-B median m",          "Wilcoxon p"};
  if (repeats) {
    names.insert(names.end(), {"Pair success A-B", "Permutation p",
                               "Pair path A-B m", "Path permutation p"});
  }
  std::vector<TableColumn> header;
  for (size_t i = 0; i < names.size(); ++i) {
    header.push_back({names[i], i >= 2});  // All but the two names.
  }
  return header;
}

TableRow Row(const Comparison& c, bool repeats) {
  TableRow row = {{c.scenario},
                  {c.a + " vs " + c.b},
                  {std::to_string(c.n_pairs)},
                  {std::to_string(c.a_only) + " / " + std::to_string(c.b_only)},
                  {PValue(c.mcnemar_p)},
                  {std::to_string(c.n_common)},
                  {c.n_common > 0 ? Fixed(c.path_median_diff_m, 2) : "-"},
                  {c.n_common > 0 ? PValue(c.wilcoxon_p) : "-"}};
  if (repeats) {
    row.push_back({Fixed(c.pair_success_diff, 3) + " (" +
                   std::to_string(c.tested_pairs) + ")"});
    row.push_back({PValue(c.permutation_p)});
    row.push_back({c.path_pairs > 0 ? Fixed(c.pair_path_diff_m, 2) + " (" +
                                          std::to_string(c.path_pairs) + ")"
                                    : "-"});
    row.push_back({c.path_pairs > 0 ? PValue(c.pair_path_permutation_p) : "-"});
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
TableModel PairedTestsTable(const Report& report) {
  const bool repeats = ComparesRepeats(report);
  TableModel table;
  table.columns = Header(repeats);
  // Nothing is bold, but the CSV keeps the `best` column of every
  // comparison table, so that one reader takes them all.
  table.bold_column = "best";
  std::string scenario;
  for (const Comparison& c : report.comparisons) {
    if (table.rows.empty() || c.scenario != scenario) {
      table.group_starts.push_back(table.rows.size());
      scenario = c.scenario;
    }
    table.rows.push_back(Row(c, repeats));
  }
  return table;
}

}  // namespace povbench
