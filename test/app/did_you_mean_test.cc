// "Did you mean": the nearest known name to a mistyped one, by edit
// distances counted by hand, and the command line's messages that use it.
#include "app/did_you_mean.h"

#include <cstdio>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/data_paths.h"
#include "common/input_error.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kPlanners = {"povnav", "povnav+", "i-dwa",
                                            "i-dwa+", "dwa-full"};

TEST(NearestName, OneEditAwayIsMeant) {
  EXPECT_EQ(NearestName("povanv", kPlanners), "povnav");  // A swap.
  EXPECT_EQ(NearestName("idwa", kPlanners), "i-dwa");     // A deletion.
  EXPECT_EQ(NearestName("dwa-fall", kPlanners), "dwa-full");
  EXPECT_EQ(NearestName("POVNAV", kPlanners), "povnav");  // Case ignored.
}

TEST(NearestName, FarOrAmbiguousNamesAreNotGuessed) {
  EXPECT_EQ(NearestName("rrt-star", kPlanners), std::nullopt);
  // "povnav-" is one edit from both povnav and povnav+.
  EXPECT_EQ(NearestName("povnav-", kPlanners), std::nullopt);
  EXPECT_EQ(NearestName("povnav", kPlanners), std::nullopt);  // Not a typo.
  EXPECT_EQ(NearestName("", kPlanners), std::nullopt);
}

TEST(NearestName, AnUnambiguousPrefixIsMeant) {
  EXPECT_EQ(NearestName("dwa-", kPlanners), "dwa-full");
  EXPECT_EQ(NearestName("po", kPlanners), std::nullopt);  // Two start so.
}

TEST(DidYouMean, CommandsAndOptionsSuggestTheirNearestName) {
  try {
    RunCommand({"tabel", "x.json"});
    FAIL() << "an unknown command ran";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("unknown command; did you mean \"table\"?"));
  }
  try {
    RunCommand({"table", "x.json", "--fromat", "csv"});
    FAIL() << "an unknown option was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("did you mean --format?"));
  }
  try {
    RunCommand({"table", "x.json", "--format", "ltex"});
    FAIL() << "an unknown format was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("did you mean \"latex\"?"));
  }
}

TEST(InputPath, ARelativePathNotHereIsLookedForBesideTheBinary) {
  // From another directory, scenarios/env1.json is the checkout's (the test
  // binary lives in build/, whose parent is the checkout).
  const std::filesystem::path before = std::filesystem::current_path();
  std::filesystem::current_path(testing::TempDir("input-path"));
  const std::string found = InputPath("scenarios/env1.json");
  EXPECT_TRUE(std::filesystem::equivalent(
      found, testing::SourcePath("scenarios/env1.json")));
  try {
    InputPath("scenarios/no_such.json");
    FAIL() << "a missing file was found";
  } catch (const InputError& e) {
    // Every place it looked, the current directory first.
    EXPECT_THAT(e.what(),
                HasSubstr("cannot open file: no such file; looked in " +
                          std::filesystem::current_path().string() +
                          "/scenarios/no_such.json, "));
  }
  std::filesystem::current_path(before);
}

}  // namespace
}  // namespace povbench
