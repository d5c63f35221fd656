#pragma once

#include <string>
#include <vector>

#include "common/palette.h"
#include "planners/api/trace.h"

namespace povbench {

// The colour of a candidate arc's score in [0, 1]: red (worst) to green.
Rgb ScoreColour(double score);

// "name: value unit", a whole number without decimals (a count is 231,
// not 231.000); the unit of a built-in planner's scalar by its name, of
// another's by its suffix (_px, _m, _s, _rad).
std::string ScalarText(const std::string& name, double value);

// One entry of a planning panel's legend: a mark drawn as the trace draws
// it (a line or a dot), and its name.
struct TraceLegendEntry {
  std::string name;
  Rgb colour;
  bool line = false;
};

// Every mark of the trace named once, and the arcs' score colours.
std::vector<TraceLegendEntry> TraceLegendEntries(const PlannerTrace& trace);

}  // namespace povbench
