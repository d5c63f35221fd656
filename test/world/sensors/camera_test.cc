// The camera against the pinhole model: every expected row, column and
// depth below is derived by hand from the mounting (forward f, height h,
// pitch p down) and the intrinsics, not from CameraModel.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "test/test_support.h"
#include "world/scenario/semantic_classes.h"
#include "world/sensors/camera_model.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kF = 0.2;  // mount_forward
constexpr double kH = 0.5;  // mount_height
const uint8_t kTree = *FindClassId("tree");
const uint8_t kRock = *FindClassId("rock");
const uint8_t kWall = *FindClassId("wall");
const uint8_t kRoad = *FindClassId("road");
const uint8_t kGrass = *FindClassId("grass");

double FocalFromFov(double width, double hfov_deg) {
  return 0.5 * width / std::tan(0.5 * hfov_deg * kPi / 180.0);
}

// A body-frame point in continuous image coordinates: the camera frame has
// x right (-y of B), y down, z along the optical axis pitched down by p.
Vector2d HandProject(double p_deg, const Vector3d& q) {
  const double p = p_deg * kPi / 180.0;
  const double fx = FocalFromFov(640, 69.4);
  const double dx = q.x() - kF;
  const double dy = q.y();
  const double dz = q.z() - kH;
  const double xc = -dy;
  const double yc = -dx * std::sin(p) - dz * std::cos(p);
  const double zc = dx * std::cos(p) - dz * std::sin(p);
  return {fx * xc / zc + 320.0, fx * yc / zc + 240.0};
}

struct View {
  Scenario scenario;
  CameraFrame frame;
};

// Renders `scenario` from a robot at (5, 20) facing +x.
View Render(Scenario scenario) {
  View view{std::move(scenario), {}};
  const TerrainMap terrain(view.scenario);
  const World world(view.scenario, {5.0, 20.0, 0.0});
  CameraRenderer renderer{view.scenario.camera};
  renderer.Render(world, terrain, &view.frame);
  return view;
}

nlohmann::json OpenField(double pitch_deg) {
  nlohmann::json j = testing::EmptyArena(40.0, 40.0);
  j["arena"]["walls"] = false;
  j["camera"] = {{"pitch_deg", pitch_deg}};
  j["obstacles"] = nlohmann::json::array();
  return j;
}

// The lowest row of column u holding `id`, or -1.
int LowestRowOf(const cv::Mat& labels, int u, uint8_t id) {
  for (int v = labels.rows - 1; v >= 0; --v) {
    if (labels.at<uint8_t>(v, u) == id) {
      return v;
    }
  }
  return -1;
}

class WallAhead : public ::testing::TestWithParam<std::tuple<double, double>> {
};

TEST_P(WallAhead, StartsAtThePredictedRowWithThePredictedDepth) {
  const auto [d, pitch] = GetParam();
  nlohmann::json j = OpenField(pitch);
  // The wall's face is d metres ahead of the camera.
  const double face = 5.0 + kF + d;
  j["obstacles"].push_back({{"shape", "box"},
                            {"center", {face + 0.25, 20.0}},
                            {"size", {0.5, 30.0}},
                            {"height", 3.0},
                            {"class", "wall"}});
  const View view = Render(testing::ScenarioFromJson(j.dump()));
  const int u = 320;
  const double predicted = HandProject(pitch, {kF + d, 0.0, 0.0}).y();
  const int lowest = LowestRowOf(view.frame.labels, u, kWall);
  ASSERT_GE(lowest, 0);
  // The boundary between the wall's last row and the ground's first row.
  EXPECT_NEAR(lowest + 1.0, predicted, 1.0) << "d=" << d << " pitch=" << pitch;
  EXPECT_EQ(view.frame.labels.at<uint8_t>(lowest + 1, u), kGrass);

  // Depth along the optical axis of the wall pixel: the ray (a, b, 1) in the
  // camera has B-frame forward component cos p - b sin p, so it meets the
  // face after d / (cos p - b sin p) units of optical depth.
  const double p = pitch * kPi / 180.0;
  const double fy = FocalFromFov(640, 69.4);
  for (int v : {lowest, lowest - 20, std::max(lowest - 60, 0)}) {
    const double b = (v + 0.5 - 240.0) / fy;
    const double expected = d / (std::cos(p) - b * std::sin(p));
    const float depth = view.frame.depth.at<float>(v, u);
    if (expected <= 6.0) {
      EXPECT_NEAR(depth, expected, 2e-3 * expected) << "row " << v;
    } else {
      EXPECT_EQ(depth, 0.0f) << "beyond depth_range";
    }
  }
  if (pitch == 0.0 && d <= 6.0) {
    // A level camera sees the whole face at optical depth d.
    EXPECT_NEAR(view.frame.depth.at<float>(lowest, u), d, 1e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(
    DistancesAndPitches, WallAhead,
    ::testing::Combine(::testing::Values(1.5, 3.0, 5.0, 8.0),
                       ::testing::Values(0.0, 10.0, 20.0)));

TEST(Camera, OffAxisCylinderSpansThePredictedColumns) {
  nlohmann::json j = OpenField(0.0);
  const double x = 6.0;
  const double y = 1.5;
  const double r = 0.4;
  j["obstacles"].push_back({{"shape", "circle"},
                            {"center", {5.0 + kF + x, 20.0 + y}},
                            {"radius", r},
                            {"height", 5.0},
                            {"class", "tree"}});
  const View view = Render(testing::ScenarioFromJson(j.dump()));
  // With zero pitch the row through the principal point is level; the
  // silhouette is bounded by the tangents from the camera, at bearings
  // atan2(y, x) +- asin(r / |(x, y)|), and u = cx - fx tan(bearing).
  const double fx = FocalFromFov(640, 69.4);
  const double centre = std::atan2(y, x);
  const double half = std::asin(r / std::hypot(x, y));
  const double u_left = 320.0 - fx * std::tan(centre + half);
  const double u_right = 320.0 - fx * std::tan(centre - half);
  int first = -1;
  int last = -1;
  for (int u = 0; u < 640; ++u) {
    if (view.frame.labels.at<uint8_t>(240, u) == kTree) {
      if (first < 0)
        first = u;
      last = u;
    }
  }
  ASSERT_GE(first, 0);
  EXPECT_NEAR(first, u_left, 1.0);
  EXPECT_NEAR(last + 1.0, u_right, 1.0);
  // Nearest point of the trunk: depth = x - r along the axis, at its centre.
  const int mid = static_cast<int>(std::lround(320.0 - fx * std::tan(centre)));
  EXPECT_NEAR(view.frame.depth.at<float>(240, mid),
              (std::hypot(x, y) - r) * std::cos(centre), 0.02);
}

TEST(Camera, LowRockDoesNotHideTheTallTreeBehindIt) {
  nlohmann::json j = OpenField(0.0);
  // A 0.3 m rock 3 m ahead (0.5 m deep), a 5 m tree 6 m ahead behind it.
  j["obstacles"].push_back({{"shape", "box"},
                            {"center", {5.0 + kF + 3.25, 20.0}},
                            {"size", {0.5, 2.0}},
                            {"height", 0.3},
                            {"class", "rock"}});
  j["obstacles"].push_back({{"shape", "circle"},
                            {"center", {5.0 + kF + 6.0, 20.0}},
                            {"radius", 0.5},
                            {"height", 5.0},
                            {"class", "tree"}});
  const View view = Render(testing::ScenarioFromJson(j.dump()));
  const cv::Mat& labels = view.frame.labels;
  const int u = 320;
  // Rays that clear the rock's far top edge (3.5 m, 0.3 m) meet the trunk
  // (front 5.5 m) before the ground, so the rock/tree boundary is where
  // that edge projects; above it the trunk fills the column to the top.
  const double boundary = HandProject(0.0, {kF + 3.5, 0.0, 0.3}).y();
  const double rock_base = HandProject(0.0, {kF + 3.0, 0.0, 0.0}).y();
  EXPECT_EQ(labels.at<uint8_t>(0, u), kTree);
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(boundary) - 2, u), kTree);
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(boundary) + 2, u), kRock);
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(rock_base) - 2, u), kRock);
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(rock_base) + 2, u), kGrass);
  int lowest_tree = LowestRowOf(labels, u, kTree);
  EXPECT_NEAR(lowest_tree + 1.0, boundary, 1.0);
}

TEST(Camera, TerrainStripShowsAtThePredictedRows) {
  nlohmann::json j = OpenField(10.0);
  // A road crossing 4 m to 5 m ahead of the body origin.
  j["ground"]["regions"] = {
      {{"class", "road"},
       {"polygon", {{9.0, 0.0}, {10.0, 0.0}, {10.0, 40.0}, {9.0, 40.0}}}}};
  j["navigable"] = {"grass", "road"};
  const View view = Render(testing::ScenarioFromJson(j.dump()));
  const double near_row = HandProject(10.0, {4.0, 0.0, 0.0}).y();
  const double far_row = HandProject(10.0, {5.0, 0.0, 0.0}).y();
  int top = -1;
  int bottom = -1;
  for (int v = 0; v < 480; ++v) {
    if (view.frame.labels.at<uint8_t>(v, 320) == kRoad) {
      if (top < 0)
        top = v;
      bottom = v;
    }
  }
  ASSERT_GE(top, 0);
  EXPECT_NEAR(top, far_row, 1.0);
  EXPECT_NEAR(bottom + 1.0, near_row, 1.0);
  const cv::Mat mask =
      NavigabilityMask(view.frame.labels, view.scenario.navigable);
  EXPECT_EQ(mask.at<uint8_t>(top, 320), 255);
  EXPECT_EQ(mask.at<uint8_t>(0, 320), 0) << "sky is never navigable";
}

TEST(Camera, HorizontalFovIsTheSpecifiedOneOrTheIntrinsicsOne) {
  CameraSpec spec;
  EXPECT_NEAR(CameraModel(spec).HorizontalFov(), 69.4 * kPi / 180.0, 1e-12);
  // An off-centre principal point: atan(100/500) left + atan(540/500) right.
  spec.fx = 500.0;
  spec.cx = 100.0;
  EXPECT_NEAR(CameraModel(spec).HorizontalFov(),
              std::atan(0.2) + std::atan(1.08), 1e-12);
}

TEST(Camera, CalibrationRoundTripsGroundPoints) {
  for (double pitch : {0.0, 10.0, 25.0}) {
    CameraSpec spec;
    spec.pitch_deg = pitch;
    const CameraModel camera(spec);
    for (const Vector2d& g : {Vector2d(2.0, 0.0), Vector2d(3.0, 1.0),
                              Vector2d(5.0, -2.0), Vector2d(10.0, 0.5)}) {
      const auto pixel = camera.ProjectGround(g);
      ASSERT_TRUE(pixel.has_value());
      const Vector2d hand = HandProject(pitch, {g.x(), g.y(), 0.0});
      EXPECT_NEAR(pixel->x(), hand.x(), 1e-9);
      EXPECT_NEAR(pixel->y(), hand.y(), 1e-9);
      const auto back = camera.GroundPoint(pixel->x(), pixel->y());
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x(), g.x(), 1e-9);
      EXPECT_NEAR(back->y(), g.y(), 1e-9);
    }
    // The vanishing line: rays level with the ground, v = cy - fy tan p.
    EXPECT_NEAR(camera.VanishingRow(),
                240.0 - FocalFromFov(640, 69.4) * std::tan(pitch * kPi / 180),
                1e-9);
    EXPECT_FALSE(camera.GroundPoint(320.0, camera.VanishingRow() - 1.0));
  }
}

TEST(Camera, SkyAboveAndGroundBelowInAnOpenField) {
  const View view = Render(testing::ScenarioFromJson(OpenField(10.0).dump()));
  EXPECT_EQ(view.frame.labels.at<uint8_t>(0, 0), kSkyClass);
  EXPECT_EQ(view.frame.depth.at<float>(0, 0), 0.0f);
  EXPECT_EQ(view.frame.labels.at<uint8_t>(479, 639), kGrass);
  // The bottom row sees the ground 0.5 / tan(p + half vfov) ahead of the
  // camera; its optical depth is that over cos of the ray's angle.
  const double fy = FocalFromFov(640, 69.4);
  const double below = 10.0 * kPi / 180 + std::atan((479.5 - 240) / fy);
  const double ahead = kH / std::tan(below);
  const double depth =
      std::hypot(ahead, kH) * std::cos(std::atan((479.5 - 240) / fy));
  EXPECT_NEAR(view.frame.depth.at<float>(479, 320), depth, 2e-3);
}

TEST(Camera, ImpossibleGeometryIsRefused) {
  CameraSpec spec;
  spec.pitch_deg = 80.0;  // The bottom rows would look backwards.
  EXPECT_THROW(CameraModel{spec}, std::invalid_argument);
  spec = CameraSpec{};
  spec.hfov_deg = 200.0;
  EXPECT_THROW(CameraModel{spec}, std::invalid_argument);
}

}  // namespace
}  // namespace povbench
