#include "world/import/gazebo_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "report/report.h"
#include "test/test_support.h"
#include "world/scenario/scenario.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
constexpr double kTight = 1e-6;  // The importer rounds to micrometres.

const std::string kBarnDir = "/work/shared/barn";

// An imported document read back as a scenario.
Scenario AsScenario(const GazeboImport& imported) {
  return ParseScenario(nlohmann::json::parse(imported.scenario.dump()),
                       "imported.json");
}

// The InputError that importing `text` throws.
InputError ImportError(const std::string& text) {
  try {
    ImportGazeboWorldText(text, "bad.world", {});
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError("", "", "");
}

// A world of one static model whose link holds `collision`.
std::string OneModel(const std::string& collision) {
  return "<sdf version='1.6'>\n<world name='w'>\n<model name='m'>\n"
         "<static>1</static>\n<link name='l'>\n" +
         collision + "\n</link>\n</model>\n</world>\n</sdf>\n";
}

void ExpectCircle(const Obstacle& o, double x, double y, double radius,
                  double height) {
  EXPECT_EQ(o.shape.kind(), ShapeKind::kCircle) << o.source;
  EXPECT_NEAR(o.shape.center().x(), x, kTight) << o.source;
  EXPECT_NEAR(o.shape.center().y(), y, kTight) << o.source;
  EXPECT_NEAR(o.shape.radius(), radius, kTight) << o.source;
  EXPECT_NEAR(o.height, height, kTight) << o.source;
  EXPECT_EQ(o.class_id, *FindClassId("pole")) << o.source;
}

void ExpectBox(const Obstacle& o, double x, double y, double sx, double sy,
               double yaw, double height) {
  // A box is a 4-point polygon: its corners are those of the expected
  // centre, sides and yaw.
  ASSERT_NE(o.shape.kind(), ShapeKind::kCircle) << o.source;
  ASSERT_EQ(o.shape.outline().size(), 4u) << o.source;
  EXPECT_NEAR(o.shape.center().x(), x, kTight) << o.source;
  EXPECT_NEAR(o.shape.center().y(), y, kTight) << o.source;
  const Polygon expected = BoxCorners({x, y}, {sx, sy}, yaw);
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR((o.shape.outline()[k] - expected[k]).norm(), 0.0, kTight)
        << o.source << " corner " << k;
  }
  EXPECT_NEAR(o.height, height, kTight) << o.source;
  EXPECT_EQ(o.class_id, *FindClassId("wall")) << o.source;
}

TEST(GazeboImport, ReadsTheSmallWorldWithComposedPoses) {
  const GazeboImport imported =
      ImportGazeboWorld(testing::SourcePath("test/world/data/small.world"), {});
  EXPECT_EQ(imported.cylinders, 4);
  EXPECT_EQ(imported.boxes, 6);
  const std::map<std::string, int> skipped = {
      {"collision of a non-static link", 2},  // robot, kiosk's door
      {"plane collision", 1},
      {"sphere collision", 1},
      {"tilted cylinder collision", 1}};
  EXPECT_EQ(imported.skipped, skipped);

  // The lowest extents are the kiosk's base (x = -3.5) and the sign
  // (y = -3 - 0.2); with the 1 m margin the arena starts at (-4.5, -4.2).
  // The highest are the shelf's leg (x = 6 + 0.05) and the lying box
  // (y = 5 + 0.5).
  const double dx = 4.5, dy = 4.2;
  EXPECT_NEAR(imported.offset.x(), dx, 1e-12);
  EXPECT_NEAR(imported.offset.y(), dy, 1e-12);
  const Scenario s = AsScenario(imported);
  EXPECT_EQ(s.name, "small");
  EXPECT_NEAR(s.arena_size.x(), 6.05 + 1.0 + dx, kTight);
  EXPECT_NEAR(s.arena_size.y(), 5.5 + 1.0 + dy, kTight);
  EXPECT_TRUE(s.walls);
  EXPECT_EQ(s.ground_class, *FindClassId("floor"));
  EXPECT_EQ(s.navigable_names, std::vector<std::string>{"floor"});
  EXPECT_FALSE(s.barn.has_value());
  EXPECT_TRUE(s.pairs.empty());

  ASSERT_EQ(s.obstacles.size(), 10u);
  // pillar: the link's z offset leaves (1, 2) as it is.
  ExpectCircle(s.obstacles[0], 1 + dx, 2 + dy, 0.2, 1.5);
  // fence at (3, 0) turned by 90 degrees: local (0, +-1) is world (-+1, 0);
  // the rail's x axis points along world y.
  ExpectCircle(s.obstacles[1], 2 + dx, 0 + dy, 0.1, 2.0);
  ExpectCircle(s.obstacles[2], 4 + dx, 0 + dy, 0.1, 2.0);
  ExpectBox(s.obstacles[3], 3 + dx, 0 + dy, 2.0, 0.1, kPi / 2, 0.5);
  // crate: the link 1 m along the model's yaw 0.5; the shell's yaw is
  // 0.5 + 0.3 + 0.2, the lid 0.5 m along the link's yaw 0.8.
  const double link_x = -2 + std::cos(0.5), link_y = 1 + std::sin(0.5);
  ExpectBox(s.obstacles[4], link_x + dx, link_y + dy, 1.0, 0.5, 1.0, 0.8);
  ExpectBox(s.obstacles[5], link_x + 0.5 * std::cos(0.8) + dx,
            link_y + 0.5 * std::sin(0.8) + dy, 0.2, 0.2, 0.8, 0.2);
  // lying_box rolled by 90 degrees: it stands on its y side (0.5 m high);
  // the footprint is its z side (1 m, now along world -y) by its x side.
  ExpectBox(s.obstacles[6], 5 + dx, 5 + dy, 1.0, 2.0, -kPi / 2, 0.5);
  // shelf (6, 0) + leg (0, 1).
  ExpectCircle(s.obstacles[7], 6 + dx, 1 + dy, 0.05, 1.0);
  // kiosk's static base.
  ExpectBox(s.obstacles[8], -3 + dx, -2 + dy, 1.0, 1.0, 0.0, 1.0);
  // sign, yaw given in degrees.
  ExpectBox(s.obstacles[9], 0 + dx, -3 + dy, 0.4, 0.2, kPi / 2, 1.0);
}

TEST(GazeboImport, OptionsNameClassesAndMargin) {
  GazeboImportOptions options;
  options.name = "yard";
  options.cylinder_class = "tree";
  options.box_class = "rock";
  options.margin = 2.0;
  const GazeboImport imported = ImportGazeboWorld(
      testing::SourcePath("test/world/data/small.world"), options);
  const Scenario s = AsScenario(imported);
  EXPECT_EQ(s.name, "yard");
  EXPECT_NEAR(imported.offset.x(), 5.5, 1e-12);
  EXPECT_NEAR(imported.offset.y(), 5.2, 1e-12);
  EXPECT_NEAR(s.arena_size.x(), 6.05 + 2.0 + 5.5, kTight);
  EXPECT_EQ(s.obstacles[0].class_id, *FindClassId("tree"));
  EXPECT_EQ(s.obstacles[3].class_id, *FindClassId("rock"));
}

TEST(GazeboImport, BarnWorldZeroHasItsCylindersOnTheGrid) {
  const std::string world = kBarnDir + "/world_0.world";
  if (!std::filesystem::exists(world)) {
    GTEST_SKIP() << world << " is not here (the repository does not ship it)";
  }
  GazeboImportOptions options;
  options.barn = true;
  options.barn_reference_length_m = 13.5;
  const GazeboImport imported = ImportGazeboWorld(world, options);
  // 418 <cylinder> elements in the file: a collision and a visual each.
  EXPECT_EQ(imported.cylinders, 209);
  EXPECT_EQ(imported.boxes, 0);
  EXPECT_EQ(imported.skipped,
            (std::map<std::string, int>{{"plane collision", 1}}));
  // The walls at Gazebo x = -4.425 and -0.075 (radius 0.075) and the row
  // at y = 0.075 bound the obstacles; the goal at y = 13 bounds the top.
  EXPECT_NEAR(imported.offset.x(), 5.5, 1e-12);
  EXPECT_NEAR(imported.offset.y(), 1.0, 1e-12);
  const Scenario s = AsScenario(imported);
  EXPECT_NEAR(s.arena_size.x(), 6.5, kTight);
  EXPECT_NEAR(s.arena_size.y(), 15.0, kTight);
  ASSERT_EQ(s.obstacles.size(), 209u);
  // unit_cylinder_0 stands at Gazebo (-0.075, 0.075).
  ExpectCircle(s.obstacles[0], 5.425, 1.075, 0.075, 1.0);
  int left_wall = 0, right_wall = 0;
  for (const Obstacle& o : s.obstacles) {
    ASSERT_EQ(o.shape.kind(), ShapeKind::kCircle);
    EXPECT_NEAR(o.shape.radius(), 0.075, kTight);
    // Every cylinder on BARN's 0.15 m lattice.
    const double i = (o.shape.center().x() - 5.5 + 4.425) / 0.15;
    const double j = (o.shape.center().y() - 1.0 - 0.075) / 0.15;
    EXPECT_NEAR(i, std::round(i), 1e-5) << o.source;
    EXPECT_NEAR(j, std::round(j), 1e-5) << o.source;
    EXPECT_TRUE(s.Contains(o.shape.center(), 1.0 + 0.075 - 1e-9)) << o.source;
    left_wall += std::abs(o.shape.center().x() - 1.075) < 1e-6;
    right_wall += std::abs(o.shape.center().x() - 5.425) < 1e-6;
  }
  EXPECT_EQ(left_wall, 64);  // Gazebo y = 0.075 to 9.525.
  EXPECT_EQ(right_wall, 64);
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_NEAR(s.pairs[0].start.x(), -2.25 + 5.5, kTight);
  EXPECT_NEAR(s.pairs[0].start.y(), 3.0 + 1.0, kTight);
  EXPECT_DOUBLE_EQ(s.pairs[0].start.z(), 1.57);
  EXPECT_NEAR(s.pairs[0].goal.x(), -2.25 + 5.5, kTight);
  EXPECT_NEAR(s.pairs[0].goal.y(), 13.0 + 1.0, kTight);
  EXPECT_DOUBLE_EQ(s.episodes.goal_tolerance, 1.0);
  EXPECT_DOUBLE_EQ(s.episodes.time_limit, 100.0);
  EXPECT_DOUBLE_EQ(s.robot.v_max, 2.0);
  ASSERT_TRUE(s.barn.has_value());
  EXPECT_DOUBLE_EQ(s.barn->reference_length_m, 13.5);

  // The committed scenario is this import with the reference path's length.
  const Scenario committed =
      LoadScenario(testing::SourcePath("scenarios/barn/world_0.json"));
  ASSERT_EQ(committed.obstacles.size(), s.obstacles.size());
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    EXPECT_NEAR(
        (committed.obstacles[k].shape.center() - s.obstacles[k].shape.center())
            .norm(),
        0.0, 1e-9);
  }
  const std::string path = kBarnDir + "/path_0.npy";
  ASSERT_TRUE(committed.barn.has_value());
  EXPECT_NEAR(committed.barn->reference_length_m,
              BarnReferenceLength(ReadNpy(path), path), kTight);
}

TEST(GazeboImport, CommittedBarnScenariosHaveTheirCylinders) {
  // Cylinder counts: half the <cylinder> elements of each world file.
  const std::map<int, size_t> cylinders = {
      {0, 209},   {25, 187},  {50, 198},  {100, 247}, {125, 317},
      {150, 292}, {200, 349}, {225, 291}, {250, 365}, {299, 277}};
  for (const auto& [n, count] : cylinders) {
    const std::string file = testing::SourcePath("scenarios/barn/world_" +
                                                 std::to_string(n) + ".json");
    const Scenario s = LoadScenario(file);
    EXPECT_EQ(s.name, "barn_" + std::to_string(n));
    EXPECT_EQ(s.obstacles.size(), count) << file;
    EXPECT_NEAR(s.arena_size.x(), 6.5, kTight) << file;
    EXPECT_NEAR(s.arena_size.y(), 15.0, kTight) << file;
    ASSERT_EQ(s.pairs.size(), 1u) << file;
    EXPECT_NEAR(s.pairs[0].start.x(), 3.25, kTight) << file;
    EXPECT_NEAR(s.pairs[0].start.y(), 4.0, kTight) << file;
    EXPECT_NEAR(s.pairs[0].goal.x(), 3.25, kTight) << file;
    EXPECT_NEAR(s.pairs[0].goal.y(), 14.0, kTight) << file;
    ASSERT_TRUE(s.barn.has_value()) << file;
    // BARN paths run from a cell on row 0 to one on row 29 (4.35 m of
    // rows), at least 2.075 m from the start and 3.575 m from the goal.
    EXPECT_GE(s.barn->reference_length_m, 10.0 - kTight) << file;
    EXPECT_LT(s.barn->reference_length_m, 20.0) << file;
    for (const Obstacle& o : s.obstacles) {
      EXPECT_EQ(o.shape.kind(), ShapeKind::kCircle);
      EXPECT_NEAR(o.shape.radius(), 0.075, kTight);
      const double column = (o.shape.center().x() - 1.075) / 0.15;
      EXPECT_NEAR(column, std::round(column), 1e-5) << o.source;
    }
  }
}

TEST(GazeboImport, BadInputIsAnErrorNamingTheFileAndPlace) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"<sdf><world name='w'>\n<model name='a'>\n</world></sdf>",
       "bad.world: line 3, column 3: malformed XML"},
      {"<world name='w'/>", "the root element is <world>, expected <sdf>"},
      {"<sdf><world name='a'/><world name='b'/></sdf>",
       "expected one <world>, found 2"},
      {OneModel(
           "<collision name='c'><geometry><plane/></geometry></collision>"),
       "bad.world: line 2: the world has no static cylinder or box"},
      {OneModel("<collision name='c'><geometry>\n<cylinder><radius>abc</radius>"
                "</cylinder></geometry></collision>"),
       "line 7 (model 'm' > link 'l' > collision 'c' > geometry > cylinder > "
       "radius): \"abc\" is not a finite number"},
      {OneModel("<collision name='c'><geometry><box><size>1 -2 1</size></box>"
                "</geometry></collision>"),
       "box > size): must be > 0 (got -2)"},
      {OneModel("<collision name='c'><geometry><box><size>1 2</size></box>"
                "</geometry></collision>"),
       "expected 3 numbers, found 2"},
      {OneModel("<collision name='c'><pose>1 2 3 4 5</pose><geometry><box/>"
                "</geometry></collision>"),
       "collision 'c' > pose): expected 6 numbers (x y z roll pitch yaw), "
       "found 5"},
      {OneModel("<collision name='c'><pose relative_to='x'>0 0 0 0 0 0</pose>"
                "<geometry><box/></geometry></collision>"),
       "poses relative to a named frame (relative_to='x') are not supported"},
      {OneModel("<collision name='c'></collision>"),
       "a collision needs a <geometry> with a shape"},
      {"<sdf><world name='w'><model name='m'><static>yes</static></model>"
       "</world></sdf>",
       "model 'm' > static): expected true, false, 1 or 0, found \"yes\""},
  };
  for (const Case& c : cases) {
    const InputError e = ImportError(c.text);
    EXPECT_EQ(e.file(), "bad.world");
    EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.text;
  }
}

TEST(GazeboImport, MissingFileIsAnInputError) {
  try {
    ImportGazeboWorld("/nonexistent/nothing.world", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("/nonexistent/nothing.world: no such file"));
  }
}

TEST(GazeboImport, SdfDefaultsAndQuaternionPoses) {
  // An empty <box/> is SDF's 1 m cube; a quaternion turns it by 90 degrees.
  const GazeboImport imported = ImportGazeboWorldText(
      OneModel("<collision name='c'><pose rotation_format='quat_xyzw'>"
               "0 0 0 0 0 0.7071067811865476 0.7071067811865476</pose>"
               "<geometry><box/></geometry></collision>"),
      "q.world", {});
  const Scenario s = AsScenario(imported);
  ASSERT_EQ(s.obstacles.size(), 1u);
  ExpectBox(s.obstacles[0], 1.5, 1.5, 1.0, 1.0, kPi / 2, 1.0);
}

// A .npy file: magic, version, header length, the dict padded to 64 bytes.
std::string Npy(const std::string& dict, const std::string& data,
                int major = 1) {
  const size_t prefix = major == 1 ? 10 : 12;
  std::string header = dict;
  while ((prefix + header.size() + 1) % 64 != 0) {
    header += ' ';
  }
  header += '\n';
  std::string out("\x93NUMPY", 6);
  out += static_cast<char>(major);
  out += '\0';
  const size_t n = header.size();
  out += static_cast<char>(n & 0xff);
  out += static_cast<char>((n >> 8) & 0xff);
  if (major != 1) {
    out += std::string(2, '\0');
  }
  return out + header + data;
}

std::string LittleEndian(int64_t v, int width) {
  std::string out;
  for (int k = 0; k < width; ++k) {
    out += static_cast<char>((static_cast<uint64_t>(v) >> (8 * k)) & 0xff);
  }
  return out;
}

TEST(Npy, ReadsAHandMadeFile) {
  std::string data;
  for (int64_t v : {26, 0, 25, -1, 3, 29}) {
    data += LittleEndian(v, 8);
  }
  const std::string file = testing::TempDir("npy") + "/path.npy";
  std::ofstream(file, std::ios::binary) << Npy(
      "{'descr': '<i8', 'fortran_order': False, 'shape': (3, 2), }", data);
  const NpyArray a = ReadNpy(file);
  EXPECT_EQ(a.shape, (std::vector<size_t>{3, 2}));
  EXPECT_EQ(a.values, (std::vector<int64_t>{26, 0, 25, -1, 3, 29}));
}

TEST(Npy, ReadsOtherWidthsAndVersionTwo) {
  const NpyArray a = ParseNpy(
      Npy("{\"descr\": \"<i2\", \"fortran_order\": False, \"shape\": (3,)}",
          LittleEndian(-2, 2) + LittleEndian(300, 2) + LittleEndian(7, 2), 2),
      "v2.npy");
  EXPECT_EQ(a.shape, (std::vector<size_t>{3}));
  EXPECT_EQ(a.values, (std::vector<int64_t>{-2, 300, 7}));
  const NpyArray b = ParseNpy(
      Npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 1), }",
          "\xff\x01"),
      "u1.npy");
  EXPECT_EQ(b.values, (std::vector<int64_t>{255, 1}));
}

TEST(Npy, RejectsWhatItCannotRead) {
  const std::string i8 = LittleEndian(1, 8) + LittleEndian(2, 8);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"NUMPY" + i8, "magic: not a numpy .npy file"},
      {Npy("{'descr': '>i8', 'fortran_order': False, 'shape': (2,), }", i8),
       "descr '>i8' is not supported"},
      {Npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", i8),
       "descr '<f8' is not supported"},
      {Npy("{'descr': '<i8', 'fortran_order': True, 'shape': (2,), }", i8),
       "fortran_order True is not supported"},
      {Npy("{'descr': '<i8', 'fortran_order': False, 'shape': (3,), }", i8),
       "data: holds 16 bytes, the shape needs 3 values of 8 bytes"},
      {Npy("{'descr': '<i8', 'fortran_order': False, 'shape': (2,), 'x': 1}",
           i8),
       "unknown key 'x'"},
      {Npy("{'descr': '<i8', 'shape': (2,), }", i8),
       "needs the keys descr, fortran_order and shape"},
  };
  for (const auto& [bytes, expected] : cases) {
    try {
      ParseNpy(bytes, "bad.npy");
      ADD_FAILURE() << "no error for " << expected;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.npy");
      EXPECT_THAT(e.what(), HasSubstr(expected));
    }
  }
}

TEST(Barn, ReferenceLengthAddsStartAndGoalSegments) {
  // Cells (15, 0) and (15, 10) are Gazebo (-2.325, 5.075) and
  // (-2.325, 6.575); the start is (-2.25, 3), the goal (-2.25, 13).
  const NpyArray path{{2, 2}, {15, 0, 15, 10}};
  EXPECT_NEAR(BarnReferenceLength(path, "p.npy"),
              std::hypot(0.075, 2.075) + 1.5 + std::hypot(0.075, 6.425), 1e-12);
  const Eigen::Vector2d cell = BarnCellToGazebo(0, 29);
  EXPECT_NEAR(cell.x(), -4.575, 1e-12);
  EXPECT_NEAR(cell.y(), 9.425, 1e-12);
  EXPECT_THROW(BarnReferenceLength(NpyArray{{4}, {1, 2, 3, 4}}, "p.npy"),
               InputError);
  EXPECT_THROW(BarnReferenceLength(NpyArray{{0, 2}, {}}, "p.npy"), InputError);
}

TEST(Barn, ScoreClipsTheTimeBetweenTwoAndEightOptimalTimes) {
  // 10 m at 2 m/s: OT = 5 s.
  EXPECT_DOUBLE_EQ(BarnScore(10.0, true, 4.0), 0.5);  // Clipped up to 10 s.
  EXPECT_DOUBLE_EQ(BarnScore(10.0, true, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(BarnScore(10.0, true, 20.0), 0.25);
  EXPECT_DOUBLE_EQ(BarnScore(10.0, true, 40.0), 0.125);
  EXPECT_DOUBLE_EQ(BarnScore(10.0, true, 90.0), 0.125);  // Clipped to 40 s.
  EXPECT_DOUBLE_EQ(BarnScore(10.0, false, 20.0), 0.0);
}

TEST(Barn, ScenarioExtensionIsReadStrictly) {
  nlohmann::json j = testing::EmptyArena(10.0, 10.0);
  j["barn"] = {{"reference_length_m", 12.5}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  ASSERT_TRUE(s.barn.has_value());
  EXPECT_DOUBLE_EQ(s.barn->reference_length_m, 12.5);
  EXPECT_FALSE(testing::ScenarioFromJson(testing::EmptyArena().dump()).barn);

  const std::vector<std::pair<nlohmann::json, std::string>> bad = {
      {{{"reference_length_m", 1}, {"top_speed", 2}},
       "barn.top_speed: unknown key"},
      {{{"reference_length_m", -1}}, "barn.reference_length_m: must be > 0"},
      {nlohmann::json::object(), "barn"},
      {3, "barn"},
  };
  for (const auto& [value, expected] : bad) {
    j["barn"] = value;
    try {
      testing::ScenarioFromJson(j.dump(), "b.json");
      ADD_FAILURE() << "no error for " << value.dump();
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("b.json: " + expected)) << value.dump();
    }
  }
}

TEST(Barn, EpisodesAndSummaryCarryTheScore) {
  nlohmann::json j = testing::EmptyArena(10.0, 10.0);
  j["barn"] = {{"reference_length_m", 6.0}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  const EpisodeResult e = testing::RunTestEpisode(s, Eigen::Vector3d(2, 5, 0),
                                                  Eigen::Vector2d(8, 5), "dwa");
  ASSERT_TRUE(e.barn_score.has_value());
  EXPECT_DOUBLE_EQ(*e.barn_score, BarnScore(6.0, e.success(), e.time_s));

  Report report;
  for (int pair = 0; pair < 2; ++pair) {
    EpisodeResult r;
    r.scenario = "barn_0";
    r.pair = pair;
    r.planner = "p";
    r.barn_score = pair == 0 ? 0.5 : 0.25;
    report.episodes.push_back(r);
  }
  EpisodeResult plain;
  plain.scenario = "env";
  plain.planner = "p";
  report.episodes.push_back(plain);
  Summarize(&report);
  const nlohmann::json written = ToJson(report);
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : written["summary"]) {
    rows[row["scenario"].get<std::string>()] = row;
  }
  EXPECT_DOUBLE_EQ(rows["barn_0"]["barn_score"].get<double>(), 0.375);
  EXPECT_FALSE(rows["env"].contains("barn_score"));
  EXPECT_DOUBLE_EQ(rows["all"]["barn_score"].get<double>(), 0.375);
}

TEST(ImportCommand, WritesALoadableScenarioAndReportsWhatItSkipped) {
  const std::string dir = testing::TempDir("import");
  const std::string out = dir + "/small.json";
  const auto result = testing::RunPovbench(
      "import " + testing::SourcePath("test/world/data/small.world") +
      " --out " + out);
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.err, HasSubstr("imported 4 cylinders and 6 boxes"));
  EXPECT_THAT(result.err, HasSubstr("sphere collision: 1"));
  EXPECT_EQ(LoadScenario(out).obstacles.size(), 10u);
}

TEST(ImportCommand, BadInputExitsTwoWithOneLine) {
  const std::string dir = testing::TempDir("import-bad");
  const std::string small = testing::SourcePath("test/world/data/small.world");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"import " + dir + "/none.world --out " + dir + "/a.json",
       dir + "/none.world: no such file"},
      {"import " + small + " --path p.npy --out " + dir + "/a.json",
       "--path: a BARN reference path needs --barn"},
      {"import " + small + " --barn --path " + dir + "/none.npy --out " + dir +
           "/a.json",
       dir + "/none.npy: no such file"},
      {"import " + small + " --cylinder-class lava --out " + dir + "/a.json",
       "--cylinder-class: unknown obstacle class \"lava\""},
      {"import " + small, "--out: is required"},
  };
  for (const auto& [arguments, expected] : cases) {
    const auto result = testing::RunPovbench(arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_THAT(result.err, HasSubstr(expected)) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1)
        << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/a.json"));
}

}  // namespace
}  // namespace povbench
