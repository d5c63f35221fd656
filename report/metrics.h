#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "report/episode_result.h"

namespace povbench {

// The one table of episode metrics. Each metric is declared once, here:
// its episode JSON key, unit, how it pools into a summary row (and that
// row's key), whether higher or lower is better, its table header and
// format. Episode JSON reading and writing, summaries, tables, the gate
// and the plots (through the report's top-level `metrics`) all read it,
// so a new metric is a member of EpisodeResult, one row in metrics.cc and
// the code in the engine that measures it.

// How a metric pools over the episodes of a (scenario, planner) row.
enum class Pool {
  kNone,             // Not summarised.
  kMean,             // Mean over the episodes that have a value.
  kMeanOverSuccess,  // Mean over the row's successes ("-" when none).
  kMeanOverCommon,   // Mean over the pairs every planner completed.
  kCountCollided,    // Episodes that ended in a collision.
};

enum class Better { kNone, kHigher, kLower };

// Where a metric stands in the comparison table.
enum class Column {
  kNone,
  kCore,         // Always shown, before the compute column.
  kWithTerrain,  // Shown when a scenario has terrain regions.
  kWhenPresent,  // Shown when any row has the value.
};

using MetricMember = std::variant<double EpisodeResult::*, int EpisodeResult::*,
                                  std::optional<double> EpisodeResult::*>;

struct MetricDef {
  std::string_view key;   // In episodes.
  std::string_view unit;  // SI; "" for ratios and counts.
  MetricMember member;
  std::string_view summary_key;  // In summary rows; "" when kNone.
  Pool pool = Pool::kNone;
  Better better = Better::kNone;
  std::string_view header;  // Table header.
  int decimals = 2;         // In tables; 0 for counts.
  Column column = Column::kNone;
  std::string_view doc;
  // An infinite value (no obstacle at all) is written as null.
  bool infinite_is_null = false;
};

// Every metric, in the order of episode JSON and of table columns.
std::span<const MetricDef> EpisodeMetrics();
// nullptr when `key` is neither an episode nor a summary key of a metric.
const MetricDef* FindMetric(std::string_view key);

// The metric's value in an episode; nullopt when it has none.
std::optional<double> MetricValue(const MetricDef& metric,
                                  const EpisodeResult& episode);
void SetMetric(const MetricDef& metric, double value, EpisodeResult* episode);

// The table as JSON, for a report's top-level `metrics` (plots and outside
// tools read units, headers and directions there).
nlohmann::json MetricTableJson();

}  // namespace povbench
