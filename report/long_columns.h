#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/metrics.h"
#include "report/report.h"
#include "report/table.h"
#include "report/table_model.h"

namespace povbench {

// A column of the long comparison table after n and success: a metric of
// the metric table (report/metrics.h), a compute clock, or an outcome's
// count (report/outcome.h).
struct LongColumn {
  enum class Kind { kMetric, kComputeWall, kComputeCpu, kOutcome };
  Kind kind = Kind::kMetric;
  const MetricDef* metric = nullptr;  // kMetric.
  std::string outcome;                // kOutcome: its name in the report.
  std::string header;
};

// The core metrics, the compute column(s) of `compute`, the optional
// metrics this report has, then the outcome counts.
std::vector<LongColumn> LongColumns(const Report& report,
                                    ComputeColumns compute);

// A column's cell for row `s`, with the value the best marks compare (none
// when the row has no value to compare).
struct ColumnValue {
  TableCell cell;
  std::optional<double> value;
};
ColumnValue ValueOf(const LongColumn& column, const SummaryRow& s);

// Which way a column's best lies: +1 larger, -1 smaller, 0 not marked.
int BestDirection(const LongColumn& column);

}  // namespace povbench
