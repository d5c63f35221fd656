#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/report.h"

namespace povbench {

// The results page's data, embedded as JSON for its script
// (report/assets/page.js): `scenarios` (the geometry of each, from the
// first of `reports` that has it, in the page's compact form), `planners`
// and `scenario_order` (the summary's order, which colours follow),
// `episodes` of `combined` (keys short: s, p, k, pl, o, t, len, spl, cl,
// why, and `tr`: the trajectory as its `trajectory_d2`, docs/formats.md)
// and `palette` (common/palette.h).
nlohmann::json PageData(const std::vector<Report>& reports,
                        const Report& combined);

}  // namespace povbench
