// Process isolation and watchdogs: a misbehaving plugin planner (test/
// reliability/misbehaving_plugin.cc) ends only its own episode, as
// planner_error naming the signal or exit status or as planner_timeout, the
// run goes on and exits 0, and isolated results equal in-process ones.
#include <filesystem>
#include <fstream>
#include <map>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::string kPlugin = POVBENCH_MISBEHAVING_PLUGIN_PATH;

// A suite of one pair of env1 for the given planner entries, with short
// watchdogs (so the hang costs seconds, not the default half minute).
std::string WriteSuite(const std::string& dir, const nlohmann::json& planners,
                       int pairs = 1, double call_s = 3) {
  const nlohmann::json suite = {
      {"schema", "povbench.suite/1"},
      {"name", "misbehaving"},
      {"scenarios", {testing::SourcePath("scenarios/env1.json")}},
      {"planners", planners},
      {"limits",
       {{"call_s", call_s}, {"episode_s", 60}, {"worker_memory_mb", 1536}}},
      {"overrides",
       {{"episodes",
         {{"pairs", pairs}, {"min_distance", 5}, {"max_distance", 9}}}}}};
  const std::string path = dir + "/suite.json";
  std::ofstream(path) << suite.dump(1);
  return path;
}

nlohmann::json Entry(const std::string& type) {
  return {{"name", type}, {"type", type}};
}

std::map<std::string, EpisodeResult> ByPlanner(const Report& report) {
  std::map<std::string, EpisodeResult> out;
  for (const EpisodeResult& e : report.episodes) {
    out[e.planner] = e;
  }
  return out;
}

TEST(Isolation, EachMisbehaviourEndsOnlyItsOwnEpisode) {
  const std::string dir = testing::TempDir("misbehaving");
  nlohmann::json planners = nlohmann::json::array();
  for (const char* type :
       {"throws", "nan", "segfault", "abort", "exit", "hang"}) {
    planners.push_back(Entry(type));
  }
  planners.push_back(
      {{"name", "slow"}, {"type", "slow"}, {"params", {{"sleep_ms", 6000}}}});
  planners.push_back({{"name", "dwa-full"}, {"type", "dwa"}});
  const std::string suite = WriteSuite(dir, planners);
  const auto r =
      testing::RunPovbench("run " + suite + " --plugin " + kPlugin +
                           " --quiet --jobs 2 --out " + dir + "/r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto e = ByPlanner(ReadReport(dir + "/r.json"));
  ASSERT_EQ(e.size(), 8u);
  // Each misbehaves after its two well-behaved calls (`after` = 2).
  EXPECT_EQ(e.at("throws").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("throws").reason, HasSubstr("misbehaving plugin threw"));
  EXPECT_EQ(e.at("nan").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("nan").reason, HasSubstr("non-finite"));
  EXPECT_EQ(e.at("segfault").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("segfault").reason, HasSubstr("signal 11"));
  EXPECT_EQ(e.at("segfault").actions, 2);
  EXPECT_EQ(e.at("abort").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("abort").reason, HasSubstr("signal 6"));
  EXPECT_EQ(e.at("exit").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("exit").reason, HasSubstr("exited with status 0"));
  EXPECT_EQ(e.at("hang").outcome, Outcome::kPlannerTimeout);
  EXPECT_THAT(e.at("hang").reason, HasSubstr("limits.call_s = 3 s"));
  EXPECT_EQ(e.at("slow").outcome, Outcome::kPlannerTimeout);
  // The built-in planner beside them ran its episode to its own end.
  EXPECT_NE(e.at("dwa-full").outcome, Outcome::kPlannerError);
  EXPECT_NE(e.at("dwa-full").outcome, Outcome::kPlannerTimeout);
}

TEST(Isolation, AnAllocationBeyondTheWorkersMemoryFailsOnlyItsEpisode) {
  // Under the worker's 1.5 GiB address space the allocation fails in the
  // planner, which fails its episode. Touching 1.5 GiB takes seconds on a
  // loaded machine, so this run's call limit is long: the limit is not what
  // is tested here.
  const std::string dir = testing::TempDir("huge-alloc");
  const std::string suite = WriteSuite(
      dir, {Entry("huge-alloc"), {{"name", "dwa"}, {"type", "dwa"}}}, 1, 120);
  const auto r = testing::RunPovbench("run " + suite + " --plugin " + kPlugin +
                                      " --quiet --out " + dir + "/r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto e = ByPlanner(ReadReport(dir + "/r.json"));
  EXPECT_EQ(e.at("huge-alloc").outcome, Outcome::kPlannerError);
  EXPECT_THAT(e.at("huge-alloc").reason, HasSubstr("bad_alloc"));
  EXPECT_NE(e.at("dwa").outcome, Outcome::kPlannerError);
}

TEST(Isolation, ResumeCompletesARunWhoseWorkerCrashed) {
  const std::string dir = testing::TempDir("crash-resume");
  const std::string suite =
      WriteSuite(dir, {Entry("segfault"), {{"name", "dwa"}, {"type", "dwa"}}});
  const std::string run = "run " + suite + " --plugin " + kPlugin +
                          " --quiet --out " + dir + "/r.json";
  ASSERT_EQ(testing::RunPovbench(run).status, 0);
  const auto again = testing::RunPovbench(run + " --resume");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(ReadReport(dir + "/r.json").episodes.size(), 2u);
}

TEST(Isolation, InProcessExitIsNeverStatusZero) {
  const std::string dir = testing::TempDir("exit-in-process");
  const std::string suite =
      WriteSuite(dir, nlohmann::json::array({Entry("exit")}));
  const auto r =
      testing::RunPovbench("run " + suite + " --plugin " + kPlugin +
                           " --quiet --isolate none --out " + dir + "/r.json");
  EXPECT_EQ(r.status, 3);
  EXPECT_THAT(r.err, HasSubstr("a planner ended the process (exit())"));
}

TEST(Isolation, IsolatedResultsEqualInProcessOnes) {
  const std::string dir = testing::TempDir("isolated-equal");
  const std::string suite =
      WriteSuite(dir,
                 {{{"name", "povnav"}, {"type", "povnav"}},
                  {{"name", "i-dwa"}, {"type", "idwa"}},
                  {{"name", "dwa"}, {"type", "dwa"}}},
                 2);
  Report reports[2];
  const char* modes[2] = {"none", "all"};
  for (int i = 0; i < 2; ++i) {
    const std::string out = dir + "/" + modes[i] + ".json";
    const auto r =
        testing::RunPovbench("run " + suite + " --quiet --jobs 2 " +
                             "--isolate " + modes[i] + " --out " + out);
    ASSERT_EQ(r.status, 0) << r.err;
    reports[i] = ReadReport(out);
  }
  ASSERT_EQ(reports[0].episodes.size(), 6u);
  EXPECT_EQ(testing::DeterministicEpisodes(reports[0]),
            testing::DeterministicEpisodes(reports[1]));
}

TEST(Isolation, UnknownModeIsRefused) {
  const auto r =
      testing::RunPovbench("run " + testing::SourcePath("scenarios/env1.json") +
                           " --isolate some --quiet --out /tmp/never.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--isolate: expected none, plugins or all"));
}

}  // namespace
}  // namespace povbench
