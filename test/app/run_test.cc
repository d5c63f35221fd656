// The run: determinism across jobs, shards and resumes; planners that fail;
// bad input.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "engine/journal.h"
#include "engine/runner.h"
#include "engine/suite.h"
#include "report/completeness.h"
#include "report/report.h"
#include "report/table.h"
#include "test/test_support.h"
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::string kTiny =
    testing::SourcePath("test/report/data/tiny_suite.json");

Report RunCli(const std::string& out, const std::string& extra) {
  const auto r = testing::RunPovbench("run " + kTiny + " --quiet --out " + out +
                                      " " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return ReadReport(out);
}

TEST(Run, JobsOneAndTwoGiveIdenticalEpisodes) {
  const std::string dir = testing::TempDir("jobs");
  const Report one = RunCli(dir + "/one.json", "--jobs 1");
  const Report two = RunCli(dir + "/two.json", "--jobs 2");
  ASSERT_EQ(one.episodes.size(), 12u);  // 2 scenarios x 2 pairs x 3 planners.
  EXPECT_EQ(testing::DeterministicEpisodes(one),
            testing::DeterministicEpisodes(two));
  EXPECT_FALSE(std::filesystem::exists(JournalPath(dir + "/one.json")));
}

TEST(Run, ThreeShardsMergedEqualTheWholeRun) {
  const std::string dir = testing::TempDir("shards");
  const Report whole = RunCli(dir + "/whole.json", "--jobs 2");
  std::string parts;
  for (int i = 1; i <= 3; ++i) {
    const Report part = RunCli(dir + "/part" + std::to_string(i) + ".json",
                               "--jobs 1 --shard " + std::to_string(i) + "/3");
    EXPECT_EQ(part.episodes.size(), 4u);
    parts += " " + dir + "/part" + std::to_string(i) + ".json";
  }
  const auto merged =
      testing::RunPovbench("merge --out " + dir + "/merged.json" + parts);
  ASSERT_EQ(merged.status, 0) << merged.err;
  const Report m = ReadReport(dir + "/merged.json");
  EXPECT_EQ(testing::DeterministicEpisodes(m),
            testing::DeterministicEpisodes(whole));
  ASSERT_EQ(m.summary.size(), whole.summary.size());
  for (size_t i = 0; i < m.summary.size(); ++i) {
    EXPECT_EQ(m.summary[i].successes, whole.summary[i].successes);
    EXPECT_DOUBLE_EQ(m.summary[i].Metric("spl"),
                     whole.summary[i].Metric("spl"));
  }
}

// Shards written with trajectories, merged in the compact form: the
// merged file holds `trajectory_d2` only, the episodes' metrics are the
// whole run's, and every sample is the whole run's to the form's 1e-3.
TEST(Run, CompactMergeKeepsTheTrajectoriesToAMillimetre) {
  const std::string dir = testing::TempDir("compact");
  const Report whole = RunCli(dir + "/whole.json", "--jobs 2 --trajectories");
  std::string parts;
  for (int i = 1; i <= 2; ++i) {
    const std::string part = dir + "/part" + std::to_string(i) + ".json";
    RunCli(part, "--trajectories --shard " + std::to_string(i) + "/2");
    parts += " " + part;
  }
  const auto merged = testing::RunPovbench(
      "merge --compact-trajectories --out " + dir + "/m.json" + parts);
  ASSERT_EQ(merged.status, 0) << merged.err;
  std::ifstream in(dir + "/m.json");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_THAT(text, HasSubstr("\"trajectory_d2\""));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("\"trajectory\"")));
  const Report m = ReadReport(dir + "/m.json");
  ASSERT_EQ(m.episodes.size(), whole.episodes.size());
  size_t samples = 0;
  for (const EpisodeResult& a : whole.episodes) {
    const auto b = std::find_if(
        m.episodes.begin(), m.episodes.end(), [&](const EpisodeResult& e) {
          return e.scenario == a.scenario && e.pair == a.pair &&
                 e.planner == a.planner;
        });
    ASSERT_NE(b, m.episodes.end());
    EXPECT_EQ(b->outcome, a.outcome);
    EXPECT_EQ(b->time_s, a.time_s);
    EXPECT_EQ(b->path_length_m, a.path_length_m);
    EXPECT_EQ(b->min_clearance_m, a.min_clearance_m);
    ASSERT_EQ(b->trajectory.size(), a.trajectory.size());
    for (size_t k = 0; k < a.trajectory.size(); ++k) {
      EXPECT_NEAR(b->trajectory[k].x, a.trajectory[k].x, 5.01e-4);
      EXPECT_NEAR(b->trajectory[k].y, a.trajectory[k].y, 5.01e-4);
      EXPECT_NEAR(b->trajectory[k].yaw, a.trajectory[k].yaw, 5.01e-4);
      EXPECT_NEAR(b->trajectory[k].t, a.trajectory[k].t, 5.01e-4);
      ++samples;
    }
  }
  EXPECT_GT(samples, 100u);
}

TEST(Run, KilledHalfwayAndResumedEqualsAnUninterruptedRun) {
  const std::string dir = testing::TempDir("resume");
  const Report whole = RunCli(dir + "/whole.json", "--jobs 2");
  const std::string out = dir + "/killed.json";
  const pid_t child = fork();
  if (child == 0) {
    execl(POVBENCH_BINARY, POVBENCH_BINARY, "run", kTiny.c_str(), "--quiet",
          "--jobs", "1", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it (no chance to clean up) once a few episodes are in the journal.
  for (int i = 0; i < 600; ++i) {
    std::ifstream journal(JournalPath(out));
    const auto lines = std::count(std::istreambuf_iterator<char>(journal),
                                  std::istreambuf_iterator<char>(), '\n');
    if (lines >= 4) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  // What it left is a valid report of finished episodes.
  const Report partial = ReadReport(out);
  EXPECT_LT(partial.episodes.size(), whole.episodes.size());
  const Report resumed = RunCli(out, "--jobs 2 --resume");
  EXPECT_EQ(testing::DeterministicEpisodes(resumed),
            testing::DeterministicEpisodes(whole));
  EXPECT_FALSE(std::filesystem::exists(JournalPath(out)));
}

TEST(Run, CtrlCWritesTheFinishedEpisodes) {
  const std::string dir = testing::TempDir("sigint");
  const std::string out = dir + "/interrupted.json";
  const pid_t child = fork();
  if (child == 0) {
    execl(POVBENCH_BINARY, POVBENCH_BINARY, "run", kTiny.c_str(), "--quiet",
          "--jobs", "1", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 600; ++i) {
    std::ifstream journal(JournalPath(out));
    if (std::count(std::istreambuf_iterator<char>(journal),
                   std::istreambuf_iterator<char>(), '\n') >= 2) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const Report partial = ReadReport(out);
  EXPECT_GE(partial.episodes.size(), 1u);
  EXPECT_LT(partial.episodes.size(), 12u);
  // Its tables say it is partial (12 episodes asked for: the tiny
  // scenario's 4 pairs x 3 planners), and which rows miss episodes.
  const Completeness c = CompletenessOf(partial);
  EXPECT_TRUE(c.partial());
  EXPECT_EQ(c.expected, 12);
  const std::string md = FormatTables(partial, TableFormat::kMarkdown);
  EXPECT_EQ(md.rfind("> **partial: " + std::to_string(c.present) + " of 12", 0),
            0u)
      << md;
  EXPECT_NE(md.find(" of 4 |"), std::string::npos) << md;
}

// Planners that fail: one throws on its tenth call, one returns NaN.
class ThrowsOnTenth : public Planner {
 public:
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override {
    if (++calls_ == 10) {
      throw std::runtime_error("tenth call");
    }
    return {0.3, 0.0};
  }

 private:
  int calls_ = 0;
};

class ReturnsNan : public Planner {
 public:
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override {
    return {std::numeric_limits<double>::quiet_NaN(), 0.0};
  }
};

TEST(Run, FailingPlannersEndTheirOwnEpisodesOnly) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  auto add = [&](const std::string& type, auto make) {
    registry.Add(
        {type, "test", {}, [make](const ParamValues&, const PlannerContext&) {
           return make();
         }});
  };
  add("throws", [] { return std::unique_ptr<Planner>(new ThrowsOnTenth); });
  add("nan", [] { return std::unique_ptr<Planner>(new ReturnsNan); });
  const std::string dir = testing::TempDir("failing");
  const std::string file = dir + "/suite.json";
  std::ofstream(file) << nlohmann::json{
      {"schema", "povbench.suite/1"},
      {"name", "failing"},
      {"scenarios", {testing::SourcePath("scenarios/env1.json")}},
      {"planners",
       {{{"name", "throws"}, {"type", "throws"}},
        {{"name", "nan"}, {"type", "nan"}},
        {{"name", "dwa-full"}, {"type", "dwa"}}}},
      {"overrides",
       {{"episodes",
         {{"pairs", 2}}}}}}.dump();
  const Suite suite = LoadSuiteOrScenario(file, registry);
  RunOptions options;
  options.out = dir + "/report.json";
  options.jobs = 2;
  const std::atomic<bool> cancel{false};
  const RunResult r = RunSuite(suite, options, cancel);
  ASSERT_EQ(r.report.episodes.size(), 6u);
  for (const EpisodeResult& e : r.report.episodes) {
    if (e.planner == "throws") {
      EXPECT_EQ(e.outcome, Outcome::kPlannerError);
      EXPECT_THAT(e.reason, HasSubstr("tenth call"));
      EXPECT_EQ(e.actions, 9);  // Nine actions, then the tenth call threw.
    } else if (e.planner == "nan") {
      EXPECT_EQ(e.outcome, Outcome::kPlannerError);
      EXPECT_THAT(e.reason, HasSubstr("non-finite"));
    } else {
      EXPECT_NE(e.outcome, Outcome::kPlannerError) << e.reason;
    }
  }
}

// Every bad input: exit 2, one line naming the file and the problem, and
// the existing report is left as it was.
TEST(Run, BadInputExitsTwoAndLeavesTheReport) {
  const std::string dir = testing::TempDir("badrun");
  const std::string report = dir + "/existing.json";
  std::ofstream(report) << "{\"keep\": true}";
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
  };
  nlohmann::json suite = {
      {"schema", "povbench.suite/1"},
      {"name", "bad"},
      {"scenarios", {testing::SourcePath("scenarios/env1.json")}},
      {"planners", {{{"name", "p"}, {"type", "povnav"}}}}};
  nlohmann::json unknown_planner = suite;
  unknown_planner["planners"][0]["type"] = "astar";
  nlohmann::json unknown_param = suite;
  unknown_param["planners"][0]["params"] = {{"w9", 1}};
  nlohmann::json missing_scenario = suite;
  missing_scenario["scenarios"] = {"nowhere/env9.json"};
  nlohmann::json other_report = {{"schema", "other.report/2"},
                                 {"episodes", nlohmann::json::array()}};
  struct Case {
    std::string arguments;
    std::string expected;
  };
  const std::string out = " --out " + report;
  const std::vector<Case> cases = {
      {"run " + dir + "/missing.json" + out, "missing.json: cannot open file"},
      {"run " + write("malformed.json", "{\"schema\": ") + out,
       "malformed.json: line 1"},
      {"run " + write("planner.json", unknown_planner.dump()) + out,
       "planners[0].type: unknown planner \"astar\""},
      {"run " + write("param.json", unknown_param.dump()) + out,
       "planners[0].params.w9: unknown parameter \"w9\""},
      {"run " + write("scenario.json", missing_scenario.dump()) + out,
       "scenarios[0]: scenario file not found"},
      {"run " + kTiny + " --shard 3/2" + out,
       "--shard: expected i/N with 1 <= i <= N"},
      {"run " + kTiny + " --planners nobody" + out,
       "--planners: no planner variant named"},
      {"merge" + out + " " + write("other.json", other_report.dump()),
       "other.json: schema: expected \"povbench.report/1\""},
  };
  for (const Case& c : cases) {
    const auto r = testing::RunPovbench(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.expected)) << c.arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    std::ifstream in(report);
    std::string content((std::istreambuf_iterator<char>(in)),
                        std::istreambuf_iterator<char>());
    EXPECT_EQ(content, "{\"keep\": true}") << c.arguments;
  }
}

}  // namespace
}  // namespace povbench
