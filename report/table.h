#pragma once

#include <string>
#include <vector>

#include "report/report.h"
#include "report/table_model.h"

namespace povbench {

// Long: a row per (scenario, planner) with every metric. Wide: a row per
// planner, success rate and SPL per scenario in columns (for ablations and
// sweeps with many variants).
enum class TableLayout { kLong, kWide };
// The compute column: per action, in the planner call's thread CPU time
// (the default: what the gate compares, and what a shared machine does not
// inflate, so a table pasted into a paper does not publish the load), in
// wall time (what a robot waits for), or both.
enum class ComputeColumns { kWall, kCpu, kBoth };

// The comparison tables of a report (docs/formats.md): per scenario
// and planner, n, success rate with its Wilson 95 % interval, SPL, path
// length over the pairs every planner completed, time to goal, collisions,
// compute p50 / p95 per action (CPU, wall or both), the optional metrics,
// and the count of every outcome; the best value of each column within a
// scenario marked (bold in Markdown, LaTeX and HTML, a `best` column in
// CSV); then the paired tests (McNemar exact on success, Wilcoxon
// signed-rank on path length). The tables are built in
// report/comparison_tables.h and written by report/table_writer.h.
std::string FormatTables(const Report& report, TableFormat format,
                         TableLayout layout = TableLayout::kLong,
                         ComputeColumns compute = ComputeColumns::kCpu);

// Several reports side by side: their episodes in one report, a planner
// that appears in more than one named `planner@label`.
Report CombineReports(const std::vector<Report>& reports,
                      const std::vector<std::string>& labels);

}  // namespace povbench
