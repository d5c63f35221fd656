#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/perturbation.h"
#include "engine/wall_limits.h"
#include "planners/registry/registry.h"
#include "world/sensors/odometry.h"
#include "world/sensors/segmentation.h"

namespace povbench {

inline constexpr const char* kSuiteSchema = "povbench.suite/1";

// One planner variant of a suite: a name (the report's key), a type from
// the registry and its parameters (given, and resolved with defaults).
struct PlannerVariant {
  std::string name;
  std::string type;
  nlohmann::json params = nlohmann::json::object();  // As given (after sweep).
  ParamValues values;                                // Resolved.
  const PlannerInfo* info = nullptr;
};

struct SuiteScenario {
  std::string path;         // As resolved (relative to the suite file).
  nlohmann::json document;  // The scenario file with the overrides applied.
};

// A suite (`povbench.suite/1`, docs/formats.md): scenarios, planner
// variants and run options. Built also from bare scenario files, which run
// every registered planner with its defaults.
struct Suite {
  std::string file;
  std::string name;
  std::string description;
  std::vector<SuiteScenario> scenarios;
  std::vector<PlannerVariant> planners;
  SegmentationSpec segmentation;
  OdometrySpec odometry;
  PerturbationSpec perturbation;  // For scenarios that run repeats.
  WallLimits limits;              // The watchdogs (`limits`).
  nlohmann::json overrides = nlohmann::json::object();
  uint64_t seed = 0;  // Mixed into pair draws and episode streams; 0 = as is.
  bool record_trajectories = false;
  nlohmann::json source = nlohmann::json::object();  // For provenance.
};

// Reads a suite file, or a scenario file (as a one-scenario suite of every
// registered planner). Sweeps expand into variants. Throws InputError
// naming the file, the JSON path and the problem.
Suite LoadSuiteOrScenario(const std::string& file,
                          const PlannerRegistry& registry);

// The same from a parsed document (`file` names it in messages and
// anchors relative scenario paths).
Suite ParseSuiteOrScenario(const nlohmann::json& document,
                           const std::string& file,
                           const PlannerRegistry& registry);

// Several files as one suite (their scenarios and planners, de-duplicated
// by name). Throws InputError on conflicting variants of one name.
Suite CombineSuites(std::vector<Suite> suites);

// `"sweep": {"w1": [a, b], "w2": [c]}` expands into one variant per
// combination of values (the last key varying fastest), named
// `name[w1=a,w2=c]`, each with its params overridden by the combination.
std::vector<std::pair<std::string, nlohmann::json>> ExpandSweep(
    const std::string& name, const nlohmann::json& params,
    const nlohmann::json& sweep, const std::string& file,
    const std::string& path);

}  // namespace povbench
