// A Python planner that cannot be loaded is blamed on where it was named:
// the report whose run used it, not a --python option nobody gave.
#include <cstdlib>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Ran {
  int status = -1;
  std::string err;
};

Ran Povbench(const std::string& args, const std::string& dir) {
  const std::string err = dir + "/err.txt";
  const std::string command = "env -u PYTHONPATH " +
                              std::string(POVBENCH_BINARY) + " " + args +
                              " >/dev/null 2>" + err;
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  return {WEXITSTATUS(status), std::string(std::istreambuf_iterator<char>(in),
                                           std::istreambuf_iterator<char>())};
}

TEST(PythonSource, AReportsPlannerThatDoesNotImportNamesTheReport) {
  const std::string dir = testing::TempDir("python-source");
  nlohmann::json report = nlohmann::json::parse(
      std::ifstream(testing::SourcePath("test/report/data/hand_report.json")));
  report["context"]["suite"]["planners"] = {
      {{"name", "a"}, {"type", "py-a"}, {"origin", "python:no_such_mod:A"}}};
  const std::string file = dir + "/r.json";
  std::ofstream(file) << report.dump();
  const Ran ran = Povbench(
      "render map " + file + " --episode s1:0:a --out " + dir + "/m.png", dir);
  EXPECT_EQ(ran.status, 2) << ran.err;
  EXPECT_THAT(ran.err, HasSubstr(file + ": context.suite.planners: "
                                        "python:no_such_mod:A: the report's "
                                        "Python planner cannot be loaded"));
  EXPECT_THAT(ran.err, HasSubstr("PYTHONPATH"));
  EXPECT_THAT(ran.err, Not(HasSubstr("--python")));
  EXPECT_EQ(std::count(ran.err.begin(), ran.err.end(), '\n'), 1) << ran.err;
}

TEST(PythonSource, AnOptionsPlannerNamesTheOption) {
  const std::string dir = testing::TempDir("python-option");
  const Ran ran = Povbench("planners --python no_such_mod:A", dir);
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.err, HasSubstr("--python: no_such_mod:A: "));
}

}  // namespace
}  // namespace povbench
