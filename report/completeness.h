#pragma once

#include <map>
#include <string>
#include <utility>

#include "report/report.h"

namespace povbench {

// How much of what its run asked for a report holds. A run cut short
// (Ctrl-C, a kill, a full disk) leaves a valid report of the episodes that
// finished; its tables must not look like those of a finished run.
struct Completeness {
  // Whether the report's context says what was asked for: the pairs each
  // scenario prepared, its trials and the planners. Not for a shard of a
  // run (it holds a part by design), a combination of reports, or reports
  // of before the context held the pairs.
  bool known = false;
  int expected = 0;  // Episodes asked for, over every row.
  int present = 0;   // Episodes in the report.
  // Episodes asked for per (scenario, planner); scenario "all" pools them.
  std::map<std::pair<std::string, std::string>, int> per_row;

  bool partial() const { return known && present < expected; }
  // The episodes asked for in a summary row, or 0 when not known.
  int ExpectedIn(const SummaryRow& row) const;
};

Completeness CompletenessOf(const Report& report);

// "partial: 46 of 500 episodes (...)" when partial, else "".
std::string PartialNote(const Completeness& completeness);

}  // namespace povbench
