// The camera renderer against the renderer it replaced
// (reference_camera_renderer.h, the pre-issue-17 code kept verbatim): every
// pixel of the labels and the depth must be bit-identical, over poses
// spread across the paper's environments, a BARN world, a world of moving
// obstacles after they moved, terrain regions and concave prisms (touching
// convex pieces), at the paper's camera and at other sizes and fan widths.
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "test/test_support.h"
#include "test/world/sensors/reference_camera_renderer.h"
#include "world/scenario/scenario.h"
#include "world/scenario/semantic_classes.h"
#include "world/sensors/camera_renderer.h"

namespace povbench {
namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(POVBENCH_SOURCE_DIR) + "/scenarios/" + name + ".json";
}

// Poses on a lattice over the arena (some inside obstacles, some facing
// the walls from close by), headings turning by an irrational step.
std::vector<Pose2> LatticePoses(const Scenario& s, int per_side) {
  std::vector<Pose2> poses;
  double yaw = 0.3;
  for (int i = 0; i < per_side; ++i) {
    for (int j = 0; j < per_side; ++j) {
      const double x = s.arena_size.x() * (i + 0.5) / per_side;
      const double y = s.arena_size.y() * (j + 0.37) / per_side;
      poses.push_back({x, y, std::remainder(yaw, 2.0 * M_PI)});
      yaw += 2.399963;  // The golden angle: headings all round.
    }
  }
  return poses;
}

// Number of pixels where the two images differ, byte for byte.
int DifferingPixels(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  int differ = 0;
  const size_t bytes = a.elemSize();
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      differ += std::memcmp(a.ptr(v, u), b.ptr(v, u), bytes) != 0;
    }
  }
  return differ;
}

struct Case {
  std::string scenario;
  int width = 640;
  int height = 480;
  int fan_rays = 0;
  int physics_steps = 0;  // Before rendering, so moving obstacles moved.
};

// Returns in how many frames each class id is in view.
std::array<int, 256> ExpectSameFrames(Scenario scenario, const Case& c) {
  scenario.camera.width = c.width;
  scenario.camera.height = c.height;
  const TerrainMap terrain(scenario);
  const CameraModel camera(scenario.camera);
  ReferenceCameraRenderer reference(camera, c.fan_rays);
  CameraRenderer renderer(scenario.camera, c.fan_rays);
  int frames_with_obstacles = 0;
  std::array<int, 256> frames_showing{};
  for (const Pose2& pose : LatticePoses(scenario, 4)) {
    World world(scenario, pose);
    for (int i = 0; i < c.physics_steps; ++i) {
      world.Step(0.0, 0.0);
    }
    CameraFrame want, got, labels_only;
    reference.Render(world, terrain, &want);
    renderer.Render(world, terrain, &got);
    renderer.Render(world, terrain, &labels_only, FrameParts{.depth = false});
    SCOPED_TRACE(c.scenario + " at (" + std::to_string(pose.x) + ", " +
                 std::to_string(pose.y) + ", " + std::to_string(pose.yaw) +
                 ") " + std::to_string(c.width) + "x" +
                 std::to_string(c.height));
    EXPECT_EQ(DifferingPixels(want.labels, got.labels), 0);
    EXPECT_EQ(DifferingPixels(want.depth, got.depth), 0);
    EXPECT_EQ(DifferingPixels(want.labels, labels_only.labels), 0);
    EXPECT_TRUE(labels_only.depth.empty());
    // The comparison means something only if obstacles are in view.
    const cv::Mat obstacle =
        (want.labels != terrain.ground_class()) & (want.labels != kSkyClass);
    frames_with_obstacles += cv::countNonZero(obstacle) > 0;
    for (int id = 0; id < 256; ++id) {
      frames_showing[id] += cv::countNonZero(want.labels == id) > 0;
    }
  }
  EXPECT_GE(frames_with_obstacles, 12);
  return frames_showing;
}

void ExpectSameFrames(const Case& c) {
  ExpectSameFrames(LoadScenario(ScenarioPath(c.scenario)), c);
}

TEST(ReferenceCamera, PaperEnvironmentsBitIdentical) {
  for (const char* env : {"env1", "env2", "env3", "env4", "env5"}) {
    ExpectSameFrames({env});
  }
}

TEST(ReferenceCamera, BarnWorldBitIdentical) {
  ExpectSameFrames({"barn/world_0"});
  ExpectSameFrames({"barn/world_100"});
}

TEST(ReferenceCamera, MovedObstaclesBitIdentical) {
  ExpectSameFrames({"studies/dynamic", 640, 480, 0, 150});
}

TEST(ReferenceCamera, TerrainRegionsBitIdentical) {
  ExpectSameFrames({"studies/selective_both"});
}

// Concave prisms, which the world splits into touching convex pieces that
// a ray crosses one after the other: taller than the camera (the fan no
// longer merges their pieces' intervals, which the first piece hides) and
// lower (whose tops show, pieces merged).
TEST(ReferenceCamera, ConcavePrismsBitIdentical) {
  nlohmann::json doc = testing::EmptyArena(20.0, 20.0);
  auto prism = [](nlohmann::json points, double height, const char* cls) {
    return nlohmann::json{{"shape", "polygon"},
                          {"points", std::move(points)},
                          {"height", height},
                          {"class", cls}};
  };
  // A U and a comb of three teeth, taller than the camera, and two Ls,
  // lower (8, 14, 6 and 5 vertices).
  const nlohmann::json u = {{4, 4}, {8, 4}, {8, 8}, {7, 8},
                            {7, 5}, {5, 5}, {5, 8}, {4, 8}};
  const nlohmann::json comb = {{3, 14}, {9, 14}, {9, 15}, {8, 15}, {8, 17},
                               {7, 17}, {7, 15}, {6, 15}, {6, 17}, {5, 17},
                               {5, 15}, {4, 15}, {4, 17}, {3, 17}};
  const nlohmann::json l = {{12, 12}, {16, 12}, {16, 13},
                            {13, 13}, {13, 16}, {12, 16}};
  doc["obstacles"] = {
      prism(u, 3.0, "building"), prism(comb, 2.0, "building"),
      prism(l, 0.3, "rock"),
      prism({{12, 4}, {16, 4}, {16, 5}, {13, 5}, {13, 8}}, 0.3, "rock")};
  const Scenario scenario = testing::ScenarioFromJson(doc.dump());
  ASSERT_GT(scenario.camera.mount_height, 0.3);  // Over the Ls,
  ASSERT_LT(scenario.camera.mount_height, 2.0);  // under the U and comb.
  const std::array<int, 256> showing = ExpectSameFrames(scenario, {"concave"});
  EXPECT_GE(showing[*FindClassId("building")], 4);
  EXPECT_GE(showing[*FindClassId("rock")], 4);
}

TEST(ReferenceCamera, OtherSizesAndFansBitIdentical) {
  ExpectSameFrames({"env3", 160, 120});
  ExpectSameFrames({"env5", 1280, 960});
  ExpectSameFrames({"env4", 640, 480, 97});
}

}  // namespace
}  // namespace povbench
