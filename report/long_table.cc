// The long comparison table: a row per (scenario, planner).
#include <optional>
#include <vector>

#include "common/fixed_text.h"
#include "report/best_marks.h"
#include "report/comparison_tables.h"
#include "report/completeness.h"
#include "report/long_columns.h"

namespace povbench {

namespace {

bool HasRepeats(const Report& report) {
  for (const SummaryRow& s : report.summary) {
    if (s.repeats > 1) {
      return true;
    }
  }
  return false;
}

// Scenario, planner, n (pairs x trials with repeats), success with its
// interval, the long columns, and with repeats the share of pairs whose
// trials ended differently.
std::vector<TableColumn> Header(const std::vector<LongColumn>& columns,
                                bool repeats) {
  std::vector<TableColumn> header = {{"Scenario", false},
                                     {"Planner", false},
                                     {repeats ? "Pairs x K" : "n", true},
                                     {"Success [95% CI]", true}};
  for (const LongColumn& c : columns) {
    header.push_back({c.header, true});
  }
  if (repeats) {
    header.push_back({"Sensitivity", true});
  }
  return header;
}

// The n cell: pairs x trials with repeats; "n of N" when the row misses
// episodes its run asked for (report/completeness.h).
std::string CountCell(const SummaryRow& s, bool repeats, int expected) {
  const std::string count =
      repeats ? std::to_string(s.pairs) + " x " + std::to_string(s.repeats)
              : std::to_string(s.n);
  if (expected <= s.n) {
    return count;
  }
  const std::string missing =
      std::to_string(s.n) + " of " + std::to_string(expected);
  return repeats ? count + " (" + missing + ")" : missing;
}

TableRow FirstCells(const SummaryRow& s, bool repeats, int expected) {
  return {{s.scenario},
          {s.planner},
          {CountCell(s, repeats, expected)},
          {Fixed(s.success_rate, 2) + " [" + Fixed(s.success_ci95.first, 2) +
           ", " + Fixed(s.success_ci95.second, 2) + "]"}};
}

constexpr size_t kSuccessColumn = 3;
constexpr size_t kFirstLongColumn = 4;

// Within each scenario: the best success rate, and the best of each
// column that has a direction.
void MarkBestPerScenario(
    const std::vector<LongColumn>& columns,
    const std::vector<std::vector<std::optional<double>>>& values,
    TableModel* table) {
  std::vector<size_t> starts = table->group_starts;
  starts.push_back(table->rows.size());
  for (size_t g = 0; g + 1 < starts.size(); ++g) {
    MarkBest(values[kSuccessColumn], starts[g], starts[g + 1], kSuccessColumn,
             true, table);
    for (size_t k = 0; k < columns.size(); ++k) {
      const int direction = BestDirection(columns[k]);
      if (direction != 0) {
        MarkBest(values[kFirstLongColumn + k], starts[g], starts[g + 1],
                 kFirstLongColumn + k, direction > 0, table);
      }
    }
  }
}

}  // namespace

TableModel LongTable(const Report& report, ComputeColumns compute) {
  const std::vector<LongColumn> columns = LongColumns(report, compute);
  const bool repeats = HasRepeats(report);
  const Completeness completeness = CompletenessOf(report);
  TableModel table;
  table.columns = Header(columns, repeats);
  table.bold_column = "best";
  // Per column: each row's value for the best marks.
  std::vector<std::vector<std::optional<double>>> values(table.columns.size());
  std::string scenario;
  for (const SummaryRow& s : report.summary) {
    if (table.rows.empty() || s.scenario != scenario) {
      table.group_starts.push_back(table.rows.size());
      scenario = s.scenario;
    }
    TableRow row = FirstCells(s, repeats, completeness.ExpectedIn(s));
    values[kSuccessColumn].push_back(s.success_rate);
    for (size_t k = 0; k < columns.size(); ++k) {
      ColumnValue v = ValueOf(columns[k], s);
      row.push_back(std::move(v.cell));
      values[kFirstLongColumn + k].push_back(v.value);
    }
    if (repeats) {
      row.push_back({Fixed(s.sensitivity, 2)});
    }
    table.rows.push_back(std::move(row));
  }
  MarkBestPerScenario(columns, values, &table);
  return table;
}

}  // namespace povbench
