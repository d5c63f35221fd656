#pragma once

#include <string>
#include <vector>

#include "report/report.h"
#include "report/stats.h"

namespace povbench {

struct HtmlPageOptions {
  // The paired tests' p values: Holm-adjusted by default, each test's
  // column one family over the whole table (a paper suite has 50 rows);
  // the page says which it shows.
  PAdjustment adjustment = PAdjustment::kHolm;
};

// The HTML results page (`povbench html`): one self-contained file, no
// network needed, in the spirit of OMPL's Planner Arena. The comparison
// table (sortable, scrolling within its box when wider than the window),
// the paired tests, figures as inline SVG (success rate and SPL per
// scenario and planner with their 95 % intervals; box plots of time to
// goal, path length and least clearance per planner and scenario, drawn
// by the page's script), and every episode with its outcome, failures
// first; choosing one (a click, or the page's address ending in
// #scenario/pair/trial/planner) highlights its row and opens its map
// (from the report's context.scenarios: arena, obstacles in their class
// colours, moving obstacles' paths, start, goal) with the trajectories of
// every planner on that pair and a replay slider over time. A report
// without trajectories gets maps with start and goal. Several reports go
// side by side as in `povbench table` (planners of more than one named
// `planner@label`).
std::string HtmlResultsPage(const std::vector<Report>& reports,
                            const std::vector<std::string>& labels,
                            const HtmlPageOptions& options = {});

}  // namespace povbench
