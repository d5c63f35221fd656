// `povbench planners NAME`: one type, or a variant of the suite and its
// type; an unknown name fails with the nearest known one.
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "common/input_error.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

std::string PlannersOutput(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"planners"};
  argv.insert(argv.end(), args.begin(), args.end());
  ::testing::internal::CaptureStdout();
  try {
    RunCommand(argv);
  } catch (...) {
    ::testing::internal::GetCapturedStdout();  // Ends the capture.
    throw;
  }
  return ::testing::internal::GetCapturedStdout();
}

// The lines that begin a type's block: "TYPE  (ORIGIN)".
int TypeBlocks(const std::string& out) {
  int blocks = 0;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    blocks += !line.empty() && line[0] != ' ' &&
              line.find("  (") != std::string::npos;
  }
  return blocks;
}

TEST(PlannersCommand, ATypeNameShowsThatTypeOnly) {
  const std::string out = PlannersOutput({"idwa"});
  EXPECT_EQ(TypeBlocks(out), 1) << out;
  EXPECT_EQ(out.rfind("idwa  (built-in)\n", 0), 0u) << out;
  EXPECT_EQ(out.find("variants of"), std::string::npos);
}

TEST(PlannersCommand, AVariantNameSaysItsTypeAndParameters) {
  const std::string suite = testing::SourcePath("scenarios/suites/paper.json");
  // povnav+ is povnav with the additions scripts/select_additions kept.
  const nlohmann::json params = nlohmann::json::parse(std::ifstream(
      testing::SourcePath("reports/tuning/povnav_plus_additions.json")));
  const std::string out = PlannersOutput({"povnav+", "--suite", suite});
  EXPECT_EQ(out.rfind("variant povnav+: type povnav, " + params.dump() +
                          "\n\npovnav  (built-in)",
                      0),
            0u)
      << out;
  EXPECT_EQ(TypeBlocks(out), 1);
}

TEST(PlannersCommand, AnUnknownNameFailsWithTheNearest) {
  try {
    PlannersOutput({"povnv"});
    FAIL() << "an unknown planner was shown";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("povnv: no planner type or variant"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean \"povnav\"?"));
  }
}

}  // namespace
}  // namespace povbench
