#pragma once

#include <string>

#include "report/report.h"

namespace povbench {

// The results page's bar charts (report/html_page.h), as inline SVG: one
// bar per scenario (and "all") and planner, in the planner's track colour
// (common/palette.h), each with its 95 % interval as a whisker. Sized from
// their labels, so that no text is cut whatever the number of scenarios
// and planners (the page's script also widens a figure whose text came
// out wider than estimated, and the page scales down one wider than the
// window). The planners' legend is the page's, one for every figure.

// Success rate with the summary's interval: Wilson's, or the pair
// bootstrap's with repeats (report/pair_estimates.h).
std::string SuccessBarChart(const Report& report);

// SPL with the summary's pair-bootstrap interval when the report has one
// (repeats), else the same bootstrap over the row's episodes, seeded as
// the summary seeds it.
std::string SplBarChart(const Report& report);

}  // namespace povbench
