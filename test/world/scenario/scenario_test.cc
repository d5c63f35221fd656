#include "world/scenario/scenario.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/json_node.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

nlohmann::json WithObstacle(nlohmann::json obstacle) {
  nlohmann::json j = testing::EmptyArena(20.0, 20.0);
  j["obstacles"] = {std::move(obstacle)};
  return j;
}

// The InputError that parsing `j` throws.
InputError ParseError(const nlohmann::json& j) {
  try {
    testing::ScenarioFromJson(j.dump(), "bad.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << j.dump();
  return InputError("", "", "");
}

TEST(Scenario, ReadsEveryDocumentedKey) {
  const Scenario s = testing::ScenarioFromJson(R"({
    "schema": "povbench.scenario/1", "name": "doc", "description": "d",
    "arena": {"size": [30, 30], "walls": true},
    "ground": {"class": "grass",
               "regions": [{"class": "road", "polygon": [[0, 14], [30, 14], [30, 16], [0, 16]]}]},
    "navigable": ["grass", "road"],
    "obstacles": [
      {"shape": "circle", "center": [5, 5], "radius": 0.4, "height": 3, "class": "tree"},
      {"shape": "box", "center": [9, 4], "size": [1, 2], "yaw": 0.3, "height": 1, "class": "rock"},
      {"shape": "polygon", "points": [[1, 1], [3, 1], [2, 3]], "height": 4, "class": "building"},
      {"shape": "circle", "center": [12, 12], "radius": 0.3, "height": 1.7, "class": "person",
       "motion": {"waypoints": [[12, 12], [18, 12]], "speed": 0.6, "loop": true}}
    ],
    "generate": [{"kind": "poisson_disk", "seed": 3, "region": [[20, 20], [29, 29]],
                  "min_gap": 2.0, "shape": "circle", "radius": [0.2, 0.5],
                  "height": [2, 4], "class": "tree"}],
    "episodes": {"pairs": 20, "seed": 1, "min_distance": 8, "max_distance": 25,
                 "clearance": 0.6, "time_limit": 120, "goal_tolerance": 0.5},
    "pairs": [{"start": [2, 8, 0.0], "goal": [27, 8]}],
    "robot": {"footprint": [0.508, 0.43], "v_max": 1.0, "omega_max": 1.5,
              "a_max": 1.0, "alpha_max": 3.0},
    "camera": {"width": 640, "height": 480, "hfov_deg": 69.4, "pitch_deg": 10,
               "mount_height": 0.5, "mount_forward": 0.2, "depth_range": 6}
  })");
  EXPECT_EQ(s.name, "doc");
  ASSERT_GE(s.obstacles.size(), 5u);
  EXPECT_EQ(s.obstacles[1].shape.outline().size(), 4u);
  EXPECT_TRUE(s.obstacles[3].is_moving());
  EXPECT_DOUBLE_EQ(s.obstacles[3].motion->speed, 0.6);
  EXPECT_EQ(s.regions.size(), 1u);
  EXPECT_TRUE(s.navigable[*FindClassId("road")]);
  EXPECT_FALSE(s.navigable[*FindClassId("tree")]);
  EXPECT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.episodes.pairs, 20);
  for (size_t i = 4; i < s.obstacles.size(); ++i) {
    EXPECT_THAT(s.obstacles[i].source, HasSubstr("generate[0]#"));
  }
}

TEST(Scenario, MalformedJsonNamesFileLineAndColumn) {
  const std::string dir = testing::TempDir("malformed");
  const std::string file = dir + "/broken.json";
  std::ofstream(file)
      << "{\n  \"schema\": \"povbench.scenario/1\",\n  \"name\": ]\n}";
  try {
    LoadScenario(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_THAT(e.place(), HasSubstr("line 3"));
    EXPECT_THAT(e.problem(), HasSubstr("malformed JSON"));
  }
}

TEST(Scenario, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadScenario("/nonexistent/povbench.json"), InputError);
}

TEST(Scenario, UnknownKeyIsNamedWithItsPath) {
  nlohmann::json j = testing::EmptyArena();
  j["arena"]["colour"] = "red";
  const InputError e = ParseError(j);
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.place(), "arena.colour");
  EXPECT_THAT(e.problem(), HasSubstr("unknown key"));
}

TEST(Scenario, NegativeRadius) {
  const InputError e = ParseError(WithObstacle({{"shape", "circle"},
                                                {"center", {5, 5}},
                                                {"radius", -0.4},
                                                {"height", 3},
                                                {"class", "tree"}}));
  EXPECT_EQ(e.place(), "obstacles[0].radius");
  EXPECT_THAT(e.problem(), HasSubstr("> 0"));
}

TEST(Scenario, StartOverlappingAnObstacle) {
  nlohmann::json j = WithObstacle({{"shape", "circle"},
                                   {"center", {5, 5}},
                                   {"radius", 0.5},
                                   {"height", 3},
                                   {"class", "tree"}});
  j["pairs"] = {{{"start", {5.6, 5.0, 0.0}}, {"goal", {15, 15}}}};
  const InputError e = ParseError(j);
  EXPECT_EQ(e.place(), "pairs[0].start");
  EXPECT_THAT(e.problem(), HasSubstr("overlaps the obstacle at obstacles[0]"));
}

TEST(Scenario, SelfIntersectingPolygon) {
  const InputError e =
      ParseError(WithObstacle({{"shape", "polygon"},
                               {"points", {{1, 1}, {3, 3}, {3, 1}, {1, 3}}},
                               {"height", 2},
                               {"class", "building"}}));
  EXPECT_EQ(e.place(), "obstacles[0].points");
  EXPECT_THAT(e.problem(), HasSubstr("self-intersects"));
}

TEST(Scenario, RegionOutsideTheArena) {
  nlohmann::json j = testing::EmptyArena(20.0, 20.0);
  j["ground"]["regions"] = {
      {{"class", "road"}, {"polygon", {{0, 5}, {25, 5}, {25, 7}, {0, 7}}}}};
  const InputError e = ParseError(j);
  EXPECT_EQ(e.place(), "ground.regions[0].polygon");
  EXPECT_THAT(e.problem(), HasSubstr("outside the arena"));
}

TEST(Scenario, OtherMistakes) {
  nlohmann::json j = testing::EmptyArena();
  j["schema"] = "povbench.scenario/2";
  EXPECT_EQ(ParseError(j).place(), "schema");

  j = WithObstacle({{"shape", "circle"},
                    {"center", {5, 5}},
                    {"radius", 0.4},
                    {"height", 3},
                    {"class", "spaceship"}});
  EXPECT_THAT(ParseError(j).problem(), HasSubstr("unknown class"));

  j = testing::EmptyArena();
  j["episodes"] = {{"min_distance", 10}, {"max_distance", 5}};
  EXPECT_EQ(ParseError(j).place(), "episodes");

  j = testing::EmptyArena();
  j["camera"] = {{"pitch_deg", 85}};
  EXPECT_THAT(ParseError(j).problem(), HasSubstr("impossible camera"));

  j = testing::EmptyArena();
  j["robot"] = {{"physics_rate", 100}, {"control_rate", 30}};
  EXPECT_EQ(ParseError(j).place(), "robot");

  j = WithObstacle({{"shape", "circle"},
                    {"center", {19.8, 5}},
                    {"radius", 0.4},
                    {"height", 3},
                    {"class", "tree"}});
  EXPECT_THAT(ParseError(j).problem(), HasSubstr("outside the arena"));
}

TEST(Scenario, OverridesPatchTheDocument) {
  nlohmann::json j = testing::EmptyArena();
  j["episodes"] = {{"pairs", 20}, {"seed", 4}};
  const nlohmann::json patched =
      ApplyOverrides(j, {{"episodes", {{"pairs", 3}}}});
  const Scenario s = ParseScenario(patched, "x.json");
  EXPECT_EQ(s.episodes.pairs, 3);
  EXPECT_EQ(s.episodes.seed, 4u);
}

// Each bad file exits `povbench view` with status 2 and one line naming the
// file, the JSON path and the problem.
TEST(Scenario, ViewExitsTwoOnEveryBadFile) {
  const std::string dir = testing::TempDir("badview");
  struct Case {
    std::string name;
    std::string text;
    std::string expected;  // In the one line of stderr.
  };
  nlohmann::json unknown = testing::EmptyArena();
  unknown["wind"] = 3;
  nlohmann::json radius = WithObstacle({{"shape", "circle"},
                                        {"center", {5, 5}},
                                        {"radius", -1},
                                        {"height", 3},
                                        {"class", "tree"}});
  nlohmann::json overlap = WithObstacle({{"shape", "circle"},
                                         {"center", {5, 5}},
                                         {"radius", 0.5},
                                         {"height", 3},
                                         {"class", "tree"}});
  overlap["pairs"] = {{{"start", {5.3, 5.0, 0.0}}, {"goal", {15, 15}}}};
  nlohmann::json polygon =
      WithObstacle({{"shape", "polygon"},
                    {"points", {{1, 1}, {3, 3}, {3, 1}, {1, 3}}},
                    {"height", 2},
                    {"class", "building"}});
  nlohmann::json region = testing::EmptyArena(20.0, 20.0);
  region["ground"]["regions"] = {
      {{"class", "road"}, {"polygon", {{-1, 5}, {5, 5}, {5, 7}, {-1, 7}}}}};
  const std::vector<Case> cases = {
      {"malformed", "{\"schema\": ", "malformed JSON"},
      {"unknown", unknown.dump(), "wind: unknown key"},
      {"radius", radius.dump(), "obstacles[0].radius: must be > 0"},
      {"overlap", overlap.dump(), "pairs[0].start: the robot's footprint"},
      {"polygon", polygon.dump(),
       "obstacles[0].points: polygon self-intersects"},
      {"region", region.dump(),
       "ground.regions[0].polygon: the region reaches outside"},
  };
  for (const Case& c : cases) {
    const std::string file = dir + "/" + c.name + ".json";
    std::ofstream(file) << c.text;
    const auto result =
        testing::RunPovbench("view " + file + " --pose 2,2,0 --out " + dir);
    EXPECT_EQ(result.status, 2) << c.name;
    EXPECT_THAT(result.err, HasSubstr(file)) << c.name;
    EXPECT_THAT(result.err, HasSubstr(c.expected)) << c.name;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1)
        << c.name << ": " << result.err;
  }
}

TEST(Scenario, ViewWritesTheThreeImages) {
  const std::string dir = testing::TempDir("view");
  const auto result = testing::RunPovbench(
      "view " + testing::SourcePath("scenarios/env3.json") +
      " --pair 0 --out " + dir);
  ASSERT_EQ(result.status, 0) << result.err;
  for (const char* name : {"labels.png", "mask.png", "depth.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
  }
  EXPECT_EQ(testing::RunPovbench("view " +
                                 testing::SourcePath("scenarios/env3.json") +
                                 " --pose 1,2 --out " + dir)
                .status,
            2);
}

}  // namespace
}  // namespace povbench

namespace povbench {
namespace {

TEST(Scenario, HugeNumbersAreMalformedJsonNotACrash) {
  // Found by the fuzzer: nlohmann throws out_of_range, not parse_error.
  EXPECT_THROW(ParseJsonText("{\"a\": 3E333}", "big.json"), InputError);
}

}  // namespace
}  // namespace povbench
