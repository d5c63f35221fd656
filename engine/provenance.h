#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "engine/suite.h"

namespace povbench {

// Where a report came from: povbench version and git commit, date, host,
// CPU, compiler, build type, library versions, and the suite as run.
nlohmann::json BuildContext(const Suite& suite, const std::string& command);

// The suite as run (scenarios with overrides applied, planner variants
// with every parameter resolved, models, seed): what must match for
// --resume and merge to join results.
nlohmann::json SuiteEcho(const Suite& suite);
std::string Fingerprint(const nlohmann::json& echo);

}  // namespace povbench
