#include "test/test_support.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/episode.h"
#include "planners/registry/registry.h"
#include "world/sim/shortest_path.h"
#include <sys/wait.h>
#include <unistd.h>

namespace povbench::testing {

Scenario ScenarioFromJson(const std::string& text, const std::string& file) {
  return ParseScenario(nlohmann::json::parse(text), file);
}

nlohmann::json EmptyArena(double size_x, double size_y) {
  return {{"schema", "povbench.scenario/1"},
          {"name", "empty"},
          {"arena", {{"size", {size_x, size_y}}, {"walls", true}}},
          {"ground", {{"class", "grass"}}},
          {"navigable", {"grass"}}};
}

EpisodeResult RunTestEpisode(const Scenario& scenario,
                             const Eigen::Vector3d& start,
                             const Eigen::Vector2d& goal,
                             const std::string& planner_type,
                             const nlohmann::json& params,
                             bool record_trajectory) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const PlannerInfo& info = registry.Get(planner_type, "test", "planner");
  const ParamValues values =
      ResolveParams(info.params, params, "test", "params");
  const RobotSpec& r = scenario.robot;
  const PlannerContext context{CameraModel(scenario.camera), r,
                               1.0 / r.control_rate};
  auto planner = info.create(values, context);
  const TerrainMap terrain(scenario);
  EpisodeSetup setup;
  setup.scenario = &scenario;
  setup.terrain = &terrain;
  setup.pair.start = start;
  setup.pair.goal = goal;
  const auto optimal = ShortestPathPlanner(scenario, r.InscribedRadius())
                           .Length(start.head<2>(), goal);
  setup.pair.optimal_length = optimal ? *optimal : 0.0;
  setup.planner_name = planner_type;
  setup.seed = 1;
  setup.record_trajectory = record_trajectory;
  return RunEpisode(setup, *planner);
}

std::string SourcePath(const std::string& relative) {
  return std::string(POVBENCH_SOURCE_DIR) + "/" + relative;
}

namespace {

// This test process's own directory under the system's temporary one:
// every TempDir lies in it, and it goes when the tests end.
std::filesystem::path ProcessTempRoot() {
  return std::filesystem::temp_directory_path() /
         ("povbench-test-" + std::to_string(::getpid()));
}

// Removes ProcessTempRoot() after the last test (gtest's global
// environments tear down once, after every test has run).
class RemoveTempRoot : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(ProcessTempRoot(), ignored);
  }
};

[[maybe_unused]] ::testing::Environment* const kRemoveTempRoot =
    ::testing::AddGlobalTestEnvironment(new RemoveTempRoot);

}  // namespace

std::string TempDir(const std::string& name) {
  const auto dir = ProcessTempRoot() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CommandResult RunPovbench(const std::string& arguments) {
  std::string err_file =
      (std::filesystem::temp_directory_path() / "povbench-stderr-XXXXXX")
          .string();
  const int fd = ::mkstemp(err_file.data());
  if (fd >= 0) {
    ::close(fd);
  }
  const std::string command =
      std::string(POVBENCH_BINARY) + " " + arguments + " 2>" + err_file;
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
    result.out.append(buffer, n);
  }
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream err;
  err << in.rdbuf();
  result.err = err.str();
  std::filesystem::remove(err_file);
  return result;
}

nlohmann::json DeterministicEpisodes(const Report& report) {
  nlohmann::json out = nlohmann::json::array();
  for (const EpisodeResult& e : report.episodes) {
    nlohmann::json j = ToJson(e);
    for (const char* key :
         {"compute_ms", "compute_cpu_ms", "compute_hist", "compute_cpu_hist"}) {
      j.erase(key);
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace povbench::testing
