#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "report/episode_result.h"
#include "report/report.h"
#include "world/scenario/scenario.h"

namespace povbench::testing {

// A scenario from JSON text (as if read from `file`).
Scenario ScenarioFromJson(const std::string& text,
                          const std::string& file = "test.json");

// A minimal valid scenario document: an empty arena of the given size with
// walls, grass, no obstacles, a default camera and robot.
nlohmann::json EmptyArena(double size_x = 30.0, double size_y = 30.0);

// Runs one episode of a built-in planner (with parameters) from `start`
// (x, y, yaw) to `goal` in `scenario`.
EpisodeResult RunTestEpisode(const Scenario& scenario,
                             const Eigen::Vector3d& start,
                             const Eigen::Vector2d& goal,
                             const std::string& planner_type,
                             const nlohmann::json& params = nlohmann::json(),
                             bool record_trajectory = false);

// The path of a file in the source tree.
std::string SourcePath(const std::string& relative);

// Runs the povbench binary with arguments; returns its exit status and
// what it wrote to stderr (and stdout in *out when given).
struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};
CommandResult RunPovbench(const std::string& arguments);

// A fresh, empty directory for a test, in this test process's own
// directory under the system's temporary one, which is removed when the
// tests end (passed or not); `name` keeps tests apart.
std::string TempDir(const std::string& name);

// A report's episodes without what depends on the machine (compute times):
// what must be equal across jobs, shards and resumes.
nlohmann::json DeterministicEpisodes(const Report& report);

}  // namespace povbench::testing
