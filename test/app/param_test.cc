// `run --param PLANNER.KEY=VALUE`, the `planners` listing of types and
// variants, and commands run from another directory than the checkout's.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::string kTiny =
    testing::SourcePath("test/report/data/tiny_suite.json");

// The echoed parameters of variant `name` in the report's suite.
nlohmann::json EchoedParams(const Report& report, const std::string& name) {
  for (const auto& v : report.context["suite"]["planners"]) {
    if (v["name"] == name) {
      return v["params"];
    }
  }
  return nullptr;
}

TEST(Param, SetsAVariantByNameAndEveryVariantOfAType) {
  const std::string dir = testing::TempDir("param");
  const auto r = testing::RunPovbench(
      "run " + kTiny +
      " --quiet --pairs 1 --planners povnav,i-dwa --param povnav.max_speed=0.8"
      " --param idwa.sim_time=2.5 --out " +
      dir + "/r.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Report report = ReadReport(dir + "/r.json");
  EXPECT_DOUBLE_EQ(EchoedParams(report, "povnav")["max_speed"].get<double>(),
                   0.8);
  EXPECT_DOUBLE_EQ(EchoedParams(report, "i-dwa")["sim_time"].get<double>(),
                   2.5);
}

TEST(Param, RefusesUnknownPlannersKeysAndValuesNamingThem) {
  const std::string out =
      " --quiet --out " + testing::TempDir("param-bad") + "/r.json";
  const auto planner =
      testing::RunPovbench("run " + kTiny + " --param nope.x=1" + out);
  EXPECT_EQ(planner.status, 2);
  EXPECT_THAT(planner.err, HasSubstr("no planner variant or type \"nope\""));
  const auto key =
      testing::RunPovbench("run " + kTiny + " --param povnav.no_key=1" + out);
  EXPECT_EQ(key.status, 2);
  EXPECT_THAT(key.err, HasSubstr("no_key"));
  const auto range = testing::RunPovbench("run " + kTiny +
                                          " --param povnav.max_speed=-3" + out);
  EXPECT_EQ(range.status, 2);
  EXPECT_THAT(range.err, HasSubstr("max_speed"));
  const auto form =
      testing::RunPovbench("run " + kTiny + " --param povnav" + out);
  EXPECT_EQ(form.status, 2);
  EXPECT_THAT(form.err, HasSubstr("PLANNER.KEY=VALUE"));
}

TEST(Planners, ListsTypesAndTheSuitesVariantNames) {
  const auto r = testing::RunPovbench("planners");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\nidwa  (built-in)"));
  EXPECT_THAT(r.out, HasSubstr("\n  i-dwa+  type idwa"));
  EXPECT_THAT(r.out, HasSubstr("\n  dwa-full  type dwa"));
}

// Runs povbench in `dir`; returns its exit status, stderr in *err.
int RunIn(const std::string& dir, const std::string& arguments,
          std::string* err) {
  const std::string err_file = dir + "/stderr.txt";
  const std::string command = "cd " + dir + " && " + POVBENCH_BINARY + " " +
                              arguments + " >/dev/null 2>" + err_file;
  const int status = std::system(command.c_str());
  std::ifstream in(err_file);
  err->assign(std::istreambuf_iterator<char>(in), {});
  return WEXITSTATUS(status);
}

TEST(AnyDirectory, TheMainJobFindsThePaperSuiteBesideTheBinary) {
  const std::string dir = testing::TempDir("elsewhere");
  std::string err;
  ASSERT_EQ(RunIn(dir, "--quiet --pairs 1 --planners dwa-full --jobs 2", &err),
            0)
      << err;
  const Report report = ReadReport(dir + "/reports/latest.json");
  EXPECT_EQ(report.episodes.size(), 5u);  // Env1..Env5, one pair each.
  EXPECT_THAT(report.context["suite"]["name"].get<std::string>(),
              HasSubstr("paper"));
  ASSERT_EQ(RunIn(dir, "planners", &err), 0) << err;
}

}  // namespace
}  // namespace povbench
