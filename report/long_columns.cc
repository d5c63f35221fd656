#include "report/long_columns.h"

#include <algorithm>
#include <cmath>

#include "common/fixed_text.h"
#include "report/outcome.h"

namespace povbench {

namespace {

// Whether any scenario of the report has terrain regions: then metres off
// the navigable set are worth a column (selective navigation).
bool HasTerrain(const Report& report) {
  const auto it = report.context.find("scenarios");
  if (it == report.context.end() || !it->is_object()) {
    return false;
  }
  for (const auto& [name, geometry] : it->items()) {
    const auto regions = geometry.find("regions");
    if (regions != geometry.end() && regions->is_array() && !regions->empty()) {
      return true;
    }
  }
  return false;
}

bool Shown(const MetricDef& m, const Report& report) {
  switch (m.column) {
    case Column::kCore:
      return true;
    case Column::kWithTerrain:
      return HasTerrain(report);
    case Column::kWhenPresent:
      return std::any_of(
          report.summary.begin(), report.summary.end(),
          [&](const SummaryRow& s) { return s.HasMetric(m.summary_key); });
    case Column::kNone:
      return false;
  }
  return false;
}

bool AnyRowHas(const Report& report, std::string_view outcome) {
  for (const SummaryRow& s : report.summary) {
    for (const auto& [name, count] : s.outcomes) {
      if (name == outcome) {
        return true;
      }
    }
  }
  return false;
}

// A reader sees why episodes failed without the JSON: the outcomes of the
// outcome table the tables always count, those any row has, then any name
// the table lacks (a summary made by other code) under its own name.
std::vector<LongColumn> OutcomeColumns(const Report& report) {
  std::vector<LongColumn> columns;
  for (const OutcomeDef& o : kOutcomes) {
    if (o.always_counted || AnyRowHas(report, o.name)) {
      columns.push_back({LongColumn::Kind::kOutcome, nullptr,
                         std::string(o.name), std::string(o.label)});
    }
  }
  for (const SummaryRow& s : report.summary) {
    for (const auto& [name, count] : s.outcomes) {
      const bool listed =
          std::any_of(columns.begin(), columns.end(),
                      [&](const LongColumn& c) { return c.outcome == name; });
      if (FindOutcome(name) == nullptr && !listed) {
        std::string header = name;
        std::replace(header.begin(), header.end(), '_', ' ');
        columns.push_back({LongColumn::Kind::kOutcome, nullptr, name, header});
      }
    }
  }
  return columns;
}

LongColumn MetricColumn(const MetricDef& m) {
  return {LongColumn::Kind::kMetric, &m, "", std::string(m.header)};
}

int OutcomeCount(const SummaryRow& s, const std::string& name) {
  for (const auto& [outcome, count] : s.outcomes) {
    if (outcome == name) {
      return count;
    }
  }
  return 0;
}

// Whether a row has a value to show (and to compare) for the metric.
bool HasValue(const MetricDef& m, const SummaryRow& s) {
  switch (m.pool) {
    case Pool::kMeanOverSuccess:
      return s.successes > 0;
    case Pool::kMeanOverCommon:
      return s.n_common > 0;
    default:
      return s.HasMetric(m.summary_key);
  }
}

TableCell MetricCell(const MetricDef& m, const SummaryRow& s) {
  if (!HasValue(m, s)) {
    return {"-"};
  }
  const double value = s.Metric(m.summary_key);
  std::string text = m.decimals == 0 ? std::to_string(std::lround(value))
                                     : Fixed(value, m.decimals);
  if (m.pool == Pool::kMeanOverCommon) {
    text += " (" + std::to_string(s.n_common) + ")";
  }
  // With repeats, the pair-level interval (report/pair_estimates.h).
  if (const auto ci = s.metric_ci95.find(m.summary_key);
      ci != s.metric_ci95.end()) {
    text += " [" + Fixed(ci->second.first, m.decimals) + ", " +
            Fixed(ci->second.second, m.decimals) + "]";
  }
  return {text};
}

}  // namespace

std::vector<LongColumn> LongColumns(const Report& report,
                                    ComputeColumns compute) {
  std::vector<LongColumn> columns;
  for (const MetricDef& m : EpisodeMetrics()) {
    if (m.column == Column::kCore) {
      columns.push_back(MetricColumn(m));
    }
  }
  if (compute != ComputeColumns::kCpu) {
    columns.push_back({LongColumn::Kind::kComputeWall, nullptr, "",
                       "Compute wall p50/p95 ms"});
  }
  if (compute != ComputeColumns::kWall) {
    columns.push_back(
        {LongColumn::Kind::kComputeCpu, nullptr, "", "Compute CPU p50/p95 ms"});
  }
  for (const MetricDef& m : EpisodeMetrics()) {
    if (m.column != Column::kCore && Shown(m, report)) {
      columns.push_back(MetricColumn(m));
    }
  }
  for (LongColumn& c : OutcomeColumns(report)) {
    columns.push_back(std::move(c));
  }
  return columns;
}

// "p50 / p95", or "-" (and nothing to mark best) when the report holds no
// time in that clock.
ColumnValue ComputeValue(double p50, double p95, int samples) {
  if (samples == 0) {
    return {{"-"}, std::nullopt};
  }
  return {{Fixed(p50, 3) + " / " + Fixed(p95, 3)}, p50};
}

ColumnValue ValueOf(const LongColumn& column, const SummaryRow& s) {
  switch (column.kind) {
    case LongColumn::Kind::kMetric: {
      const MetricDef& m = *column.metric;
      ColumnValue v{MetricCell(m, s), std::nullopt};
      if (HasValue(m, s)) {
        v.value = s.Metric(m.summary_key);
      }
      return v;
    }
    case LongColumn::Kind::kComputeWall:
      return ComputeValue(s.compute_p50_ms, s.compute_p95_ms,
                          s.compute_samples);
    case LongColumn::Kind::kComputeCpu:
      return ComputeValue(s.compute_cpu_p50_ms, s.compute_cpu_p95_ms,
                          s.compute_cpu_samples);
    case LongColumn::Kind::kOutcome: {
      const int n = OutcomeCount(s, column.outcome);
      return {{std::to_string(n)}, static_cast<double>(n)};
    }
  }
  return {};
}

int BestDirection(const LongColumn& column) {
  switch (column.kind) {
    case LongColumn::Kind::kMetric:
      return column.metric->better == Better::kNone     ? 0
             : column.metric->better == Better::kHigher ? 1
                                                        : -1;
    case LongColumn::Kind::kComputeWall:
    case LongColumn::Kind::kComputeCpu:
      return -1;
    case LongColumn::Kind::kOutcome:
      return 0;  // Counts: the success rate already marks the best.
  }
  return 0;
}

}  // namespace povbench
