// The README's CI recipe for one's own planner (scripts/gate-plugin), end
// to end with the example plugin: record a baseline, a rerun passes, a
// planner made worse fails, and the plugin's run is refused against the
// built-in planners' baseline (the old recipe gated nothing).
#include <cstdlib>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

struct ScriptResult {
  int status = -1;
  std::string out;
};

// Runs scripts/gate-plugin with the example plugin and the test's binary;
// 4 pairs a scenario, one trial each, to stay quick.
ScriptResult GatePlugin(const std::string& dir, const std::string& arguments) {
  const std::string out_file = dir + "/out.txt";
  const std::string command = "POVBENCH=" + std::string(POVBENCH_BINARY) + " " +
                              testing::SourcePath("scripts/gate-plugin") + " " +
                              arguments + " >" + out_file + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out_file);
  return {WEXITSTATUS(status), std::string(std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>())};
}

TEST(GatePlugin, TheReadmeRecipeGatesThePluginsOwnPlanner) {
  const std::string dir = testing::TempDir("gate-plugin");
  const std::string plugin = POVBENCH_PLUGIN_PATH;
  const std::string args = plugin + " goal-seeker " + dir + "/baseline.json";
  const std::string small = " --pairs 4 --repeats 1";

  EXPECT_EQ(GatePlugin(dir, args + small).status, 2);  // No baseline yet.
  ASSERT_EQ(GatePlugin(dir, "--record " + args + small).status, 0);
  const Report baseline = ReadReport(dir + "/baseline.json");
  ASSERT_EQ(baseline.episodes.size(), 8u);  // env2, env4 x 4 pairs.
  for (const EpisodeResult& e : baseline.episodes) {
    EXPECT_EQ(e.planner, "goal-seeker");
  }
  // The example reaches the goal of some env2 pairs: there is something to
  // lose.
  ASSERT_GT(baseline.summary[0].successes, 0);

  const ScriptResult same = GatePlugin(dir, args + small);
  EXPECT_EQ(same.status, 0) << same.out;
  EXPECT_THAT(same.out, HasSubstr("gate passed"));

  // A planner that never drives succeeds nowhere.
  const ScriptResult worse =
      GatePlugin(dir, args + small + " --param goal-seeker.speed=0");
  EXPECT_EQ(worse.status, 1) << worse.out;
  EXPECT_THAT(worse.out,
              HasSubstr("| **FAIL** | env2 | goal-seeker | success rate |"));

  // Fewer pairs than the baseline: fails, however good they are.
  const ScriptResult fewer = GatePlugin(dir, args + " --pairs 2 --repeats 1");
  EXPECT_EQ(fewer.status, 1) << fewer.out;
  EXPECT_THAT(fewer.out, HasSubstr("pairs x trials covered"));

  // The built-in planners' baseline has no row of the plugin's planner.
  const auto mixed = testing::RunPovbench(
      "gate --baseline " + testing::SourcePath("reports/baseline-smoke.json") +
      " " + dir + "/gate-run.json");
  EXPECT_EQ(mixed.status, 2);
  EXPECT_THAT(mixed.err, HasSubstr("no (scenario, planner) row in common"));
}

}  // namespace
}  // namespace povbench
