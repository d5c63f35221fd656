#pragma once

#include <string>
#include <vector>

#include "report/report.h"

namespace povbench {

// The HTML results page (`povbench html`): one self-contained file, no
// network needed, in the spirit of OMPL's Planner Arena. The comparison
// table (sortable), the paired tests, figures drawn as inline SVG (success
// rate and SPL per scenario and planner), and every episode with its
// outcome, failures first; choosing one opens its map (from the report's
// context.scenarios: arena, obstacles in their class colours, moving
// obstacles' paths, start, goal) with the trajectories of every planner on
// that pair and a replay slider over time. A report without trajectories
// gets maps with start and goal. Several reports go side by side as in
// `povbench table` (planners of more than one named `planner@label`).
std::string HtmlResultsPage(const std::vector<Report>& reports,
                            const std::vector<std::string>& labels);

}  // namespace povbench
