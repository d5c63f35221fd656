// Scenario-declared classes (a "pillar", a "crate") next to the built-in
// ones, and keys foreign to an obstacle's shape.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "test/test_support.h"
#include "world/scenario/scenario.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

InputError ParseError(const nlohmann::json& j) {
  try {
    ParseScenario(j, "bad.json");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

nlohmann::json WithPillarAndCrate() {
  nlohmann::json j = testing::EmptyArena(20.0, 20.0);
  j.erase("navigable");  // The default set, below.
  j["classes"] = {
      {{"name", "pillar"}, {"colour", {200, 10, 20}}},
      {{"name", "crate"}, {"colour", {5, 6, 7}}, {"navigable", false}},
      {{"name", "carpet"}, {"navigable", true}}};
  j["obstacles"] = {{{"shape", "circle"},
                     {"center", {5, 5}},
                     {"radius", 0.3},
                     {"height", 2.0},
                     {"class", "pillar"}},
                    {{"shape", "box"},
                     {"center", {8, 8}},
                     {"size", {1, 1}},
                     {"height", 1.0},
                     {"class", "crate"}},
                    {{"shape", "circle"},
                     {"center", {12, 12}},
                     {"radius", 0.3},
                     {"height", 2.0},
                     {"class", "tree"}}};
  j["ground"]["regions"] = {
      {{"class", "carpet"}, {"polygon", {{1, 1}, {4, 1}, {4, 3}, {1, 3}}}}};
  return j;
}

TEST(DeclaredClasses, TakeIdsFrom64OnWithTheirNamesAndColours) {
  const Scenario s = ParseScenario(WithPillarAndCrate(), "s.json");
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].class_id, 64);  // Declared first.
  EXPECT_EQ(s.obstacles[1].class_id, 65);
  EXPECT_EQ(s.obstacles[2].class_id, 11);  // tree, built in.
  EXPECT_EQ(s.classes.Name(64), "pillar");
  EXPECT_EQ(s.classes.Name(11), "tree");
  EXPECT_EQ(s.classes.Rgb(64), (std::array<uint8_t, 3>{200, 10, 20}));
  EXPECT_EQ(s.classes.Rgb(66), (std::array<uint8_t, 3>{128, 128, 128}));
}

TEST(DeclaredClasses, NavigableByDefaultOnlyWhenTheySaySo) {
  const Scenario s = ParseScenario(WithPillarAndCrate(), "s.json");
  // No `navigable` list: grass, the terrain class and carpet (declared
  // navigable); pillar and crate not.
  EXPECT_TRUE(s.navigable[1]);
  EXPECT_TRUE(s.navigable[66]);
  EXPECT_FALSE(s.navigable[64]);
  EXPECT_FALSE(s.navigable[65]);
  EXPECT_THAT(s.navigable_names,
              ::testing::UnorderedElementsAre("grass", "carpet"));
}

TEST(DeclaredClasses, AnUndeclaredUnknownClassIsStillAnError) {
  nlohmann::json j = WithPillarAndCrate();
  j["obstacles"][1]["class"] = "barrel";
  const InputError e = ParseError(j);
  EXPECT_EQ(e.place(), "obstacles[1].class");
  EXPECT_THAT(e.what(), HasSubstr("unknown class \"barrel\""));
  EXPECT_THAT(e.what(), HasSubstr("pillar, crate, carpet"));
}

TEST(DeclaredClasses, NamesMustBeNewAndColoursBytes) {
  nlohmann::json twice = WithPillarAndCrate();
  twice["classes"][1]["name"] = "pillar";
  EXPECT_EQ(ParseError(twice).place(), "classes[1].name");
  nlohmann::json builtin = WithPillarAndCrate();
  builtin["classes"][0]["name"] = "tree";
  EXPECT_EQ(ParseError(builtin).place(), "classes[0].name");
  nlohmann::json colour = WithPillarAndCrate();
  colour["classes"][0]["colour"] = {0, 256, 0};
  EXPECT_EQ(ParseError(colour).place(), "classes[0].colour[1]");
  nlohmann::json key = WithPillarAndCrate();
  key["classes"][0]["color"] = {0, 0, 0};
  EXPECT_EQ(ParseError(key).place(), "classes[0].color");
}

TEST(ShapeKeys, AKeyOfAnotherShapeIsAnErrorWithItsPath) {
  nlohmann::json radius_on_box = WithPillarAndCrate();
  radius_on_box["obstacles"][1]["radius"] = 0.5;
  const InputError box = ParseError(radius_on_box);
  EXPECT_EQ(box.place(), "obstacles[1].radius");
  EXPECT_THAT(box.what(), HasSubstr("does not belong to a box"));
  nlohmann::json size_on_circle = WithPillarAndCrate();
  size_on_circle["obstacles"][0]["size"] = {1, 1};
  EXPECT_EQ(ParseError(size_on_circle).place(), "obstacles[0].size");
  nlohmann::json yaw_on_circle = WithPillarAndCrate();
  yaw_on_circle["obstacles"][2]["yaw"] = 0.1;
  EXPECT_EQ(ParseError(yaw_on_circle).place(), "obstacles[2].yaw");
  nlohmann::json generator = WithPillarAndCrate();
  generator["generate"] = {{{"kind", "poisson_disk"},
                            {"seed", 1},
                            {"region", {{2, 2}, {18, 18}}},
                            {"min_gap", 2.0},
                            {"shape", "box"},
                            {"size", {0.5, 0.8}},
                            {"radius", {0.2, 0.3}},
                            {"height", {1, 2}},
                            {"class", "crate"}}};
  EXPECT_EQ(ParseError(generator).place(), "generate[0].radius");
}

}  // namespace
}  // namespace povbench
