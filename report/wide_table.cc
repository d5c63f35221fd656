// The wide comparison table: a row per planner, success rate and SPL per
// scenario in columns (for ablations and sweeps with many variants).
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "common/fixed_text.h"
#include "report/best_marks.h"
#include "report/comparison_tables.h"
#include "report/completeness.h"

namespace povbench {

TableModel WideTable(const Report& report) {
  const std::vector<std::string> scenarios =
      SummaryOrder(report, &SummaryRow::scenario);
  const std::vector<std::string> planners =
      SummaryOrder(report, &SummaryRow::planner);
  std::map<std::pair<std::string, std::string>, const SummaryRow*> cell;
  for (const SummaryRow& s : report.summary) {
    cell[{s.planner, s.scenario}] = &s;
  }
  const Completeness completeness = CompletenessOf(report);
  TableModel table;
  table.bold_column = "best";
  table.columns = {{"Planner", false}};
  for (const std::string& s : scenarios) {
    table.columns.push_back({s + " success", true});
    table.columns.push_back({s + " SPL", true});
  }
  // Per column: each planner's value, none where it did not run.
  std::vector<std::vector<std::optional<double>>> values(table.columns.size());
  for (const std::string& p : planners) {
    TableRow row = {{p}};
    for (size_t k = 0; k < scenarios.size(); ++k) {
      const auto it = cell.find({p, scenarios[k]});
      if (it == cell.end()) {
        row.insert(row.end(), {{"-"}, {"-"}});
        values[1 + 2 * k].push_back(std::nullopt);
        values[2 + 2 * k].push_back(std::nullopt);
        continue;
      }
      const SummaryRow& s = *it->second;
      // The episodes behind the rate, "n of N" when some are missing.
      const int expected = completeness.ExpectedIn(s);
      row.push_back({Fixed(s.success_rate, 2) + " (" + std::to_string(s.n) +
                     (expected > s.n ? " of " + std::to_string(expected) : "") +
                     ")"});
      row.push_back({Fixed(s.Metric("spl"), 3)});
      values[1 + 2 * k].push_back(s.success_rate);
      values[2 + 2 * k].push_back(s.Metric("spl"));
    }
    table.rows.push_back(std::move(row));
  }
  for (size_t c = 1; c < table.columns.size(); ++c) {
    MarkBest(values[c], 0, table.rows.size(), c, true, &table);
  }
  return table;
}

}  // namespace povbench
