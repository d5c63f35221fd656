// import-barn on a folder laid out like a checkout of the BARN challenge's
// repository, made from BARN's worlds 0 and 1 (test/app/data/barn): the
// expected values come from BARN's protocol (scenarios/barn/README.md) and
// the Jackal's limits, not from the importer.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// A checkout with worlds 0 and 1 (paths under path_files/).
std::string FakeCheckout(const std::string& name) {
  const fs::path root = testing::TempDir(name);
  const fs::path barn = root / "jackal_helper/worlds/BARN";
  fs::create_directories(barn / "path_files");
  for (const char* n : {"0", "1"}) {
    const fs::path data = testing::SourcePath("test/app/data/barn");
    fs::copy_file(data / (std::string("world_") + n + ".world"),
                  barn / (std::string("world_") + n + ".world"));
    fs::copy_file(data / (std::string("path_") + n + ".npy"),
                  barn / "path_files" / (std::string("path_") + n + ".npy"));
  }
  return root.string();
}

TEST(ImportBarn, ImportsEveryWorldAndWritesBarnsSuites) {
  const std::string checkout = FakeCheckout("barn-checkout");
  const fs::path out = fs::path(testing::TempDir("barn-out")) / "barn";
  const auto r = testing::RunPovbench("import-barn " + checkout + " --out " +
                                      out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The 298 worlds not there are named on one line.
  EXPECT_THAT(r.err, HasSubstr("298 worlds: 2, 3, 4, 5, 6, 7,"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);

  const nlohmann::json s = ReadJson(out / "world_0.json");
  EXPECT_EQ(s["name"], "barn_0");
  // BARN's start (-2.25, 3, 1.57) and goal (-2.25, 13), moved by (5.5, 1).
  EXPECT_EQ(s["pairs"][0]["start"], nlohmann::json({3.25, 4.0, 1.57}));
  EXPECT_EQ(s["pairs"][0]["goal"], nlohmann::json({3.25, 14.0}));
  EXPECT_EQ(s["episodes"]["time_limit"], 100.0);
  EXPECT_EQ(s["episodes"]["goal_tolerance"], 1.0);
  EXPECT_EQ(s["episodes"]["stuck_progress"], 0.0);  // No stuck rule.
  // The Jackal: 2 m/s, 4 rad/s, 20 m/s^2, 25 rad/s^2; BARN's 20 Hz.
  EXPECT_EQ(s["robot"]["v_max"], 2.0);
  EXPECT_EQ(s["robot"]["omega_max"], 4.0);
  EXPECT_EQ(s["robot"]["a_max"], 20.0);
  EXPECT_EQ(s["robot"]["alpha_max"], 25.0);
  EXPECT_EQ(s["robot"]["control_rate"], 20.0);
  // World 0's reference path, as BARN's tables give it.
  EXPECT_NEAR(s["barn"]["reference_length_m"].get<double>(), 13.5923, 1e-4);
  EXPECT_TRUE(fs::exists(out / "world_1.json"));

  // The test protocol holds world 0 (a multiple of 6), not world 1.
  const nlohmann::json test = ReadJson(out / "barn-test.json");
  EXPECT_EQ(test["scenarios"], nlohmann::json({"world_0.json"}));
  EXPECT_EQ(test["repeats"], 10);
  const nlohmann::json all = ReadJson(out / "barn-all.json");
  EXPECT_EQ(all["scenarios"], nlohmann::json({"world_0.json", "world_1.json"}));
  // Every built-in planner a bare scenario runs, BARN's own baseline first.
  std::vector<std::string> planners;
  for (const auto& p : all["planners"]) {
    planners.push_back(p["name"]);
  }
  EXPECT_THAT(planners, ::testing::ElementsAre("nav-stack", "povnav", "povnav+",
                                               "i-dwa", "i-dwa+", "dwa-full"));
  EXPECT_EQ(test["planners"], all["planners"]);
}

TEST(ImportBarn, AFolderThatIsNoCheckoutIsOneLineAndStatus2) {
  const std::string dir = testing::TempDir("barn-empty");
  const auto r =
      testing::RunPovbench("import-barn " + dir + " --out " + dir + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("jackal_helper/worlds/BARN"));
  EXPECT_THAT(r.err, HasSubstr("not a checkout of the BARN challenge"));
}

}  // namespace
}  // namespace povbench
