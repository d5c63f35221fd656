#pragma once

#include "report/report.h"
#include "report/stats.h"
#include "report/table.h"
#include "report/table_model.h"

namespace povbench {

// The comparison tables of a report as table models (report/table.h says
// what each holds; report/table_writer.h writes them). The best value of
// each column within a scenario is bold.

// A row per (scenario, planner) with every metric (long_table.cc).
TableModel LongTable(const Report& report, ComputeColumns compute);
// A row per planner, success rate and SPL per scenario (wide_table.cc).
TableModel WideTable(const Report& report);
// The paired tests of report.comparisons (paired_tests_table.cc). With
// kHolm each p-value column is one family, adjusted over the rows where
// its test was run (the whole table: every scenario and pair of
// planners), and its header says "(Holm)".
TableModel PairedTestsTable(const Report& report,
                            PAdjustment adjustment = PAdjustment::kNone);

// Whether a comparison is over pairs of several trials: then the tests of
// record are the pair-level ones (the last columns).
bool ComparesRepeats(const Report& report);

}  // namespace povbench
