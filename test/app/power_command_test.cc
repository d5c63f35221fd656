// `povbench power`: the table of the hand report, and bad input exits 2
// with one line naming the option or file.
#include <algorithm>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::string kHand =
    testing::SourcePath("test/report/data/hand_report.json");

TEST(PowerCommand, TablesTheHandReport) {
  // d = 0, 1, -1, 0: s_d = sqrt(2/3); n = 2.8016^2 * (2/3) / 0.5^2 = 20.9.
  const auto r = testing::RunPovbench("power " + kHand + " --effect 0.5");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("| s1 | a vs b | 4 | 1 | 0.000 | 0.816 | "
                               "0.500 | 21 | 17 more |"));
  EXPECT_THAT(r.out, HasSubstr("effect: D = 0.5."));
  // Without --effect the observed difference, 0: no count, and why.
  const auto observed = testing::RunPovbench("power " + kHand);
  EXPECT_THAT(observed.out, HasSubstr("| - [1] | - |"));
  EXPECT_THAT(observed.out, HasSubstr("- [1] no difference observed"));
  const auto json =
      testing::RunPovbench("power " + kHand + " --format json --alpha 0.01");
  EXPECT_EQ(json.status, 0) << json.err;
  EXPECT_EQ(nlohmann::json::parse(json.out)["alpha"], 0.01);
}

TEST(PowerCommand, BadInputExitsTwoWithOneLine) {
  const std::string dir = testing::TempDir("badpower");
  const std::string lonely = dir + "/one-planner.json";
  std::ofstream(lonely) << R"({"schema": "povbench.report/1", "episodes": [
      {"scenario": "s", "pair": 0, "planner": "a", "outcome": "success"}]})";
  struct Case {
    std::string arguments;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"power", "arguments: usage: povbench power R.json"},
      {"power " + kHand + " " + kHand, "arguments: usage"},
      {"power " + kHand + " --alpha 1.5", "--alpha: must be in (0, 1)"},
      {"power " + kHand + " --alpha x", "--alpha: \"x\" is not a number"},
      {"power " + kHand + " --power 0", "--power: must be in (0, 1)"},
      {"power " + kHand + " --power 0.01", "--power: must be more than alpha"},
      {"power " + kHand + " --effect 0", "--effect: must be in (0, 1]"},
      {"power " + kHand + " --effect 1.5", "--effect: must be in (0, 1]"},
      {"power " + kHand + " --format tex", "--format: unknown format"},
      {"power " + kHand + " --trials 3", "--trials: unknown option"},
      {"power " + dir + "/missing.json", "missing.json: cannot open file"},
      {"power " + lonely, "one-planner.json: episodes: no scenario with two"},
  };
  for (const Case& c : cases) {
    const auto r = testing::RunPovbench(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.expected)) << c.arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace povbench
