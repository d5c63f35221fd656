// The DWA core and i-DWA's obstacles, against hand-computed answers.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "planners/dwa/dwa_core.h"
#include "planners/idwa/image_obstacles.h"
#include "planners/motion/footprint_distance.h"
#include "planners/motion/obstacle_field.h"
#include "planners/vision/horizon.h"
#include "test/test_support.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench::dwa {
namespace {

using Eigen::Vector2d;
using motion::FootprintCircleDistance;
using motion::FootprintPointDistance;
using motion::FootprintPolygonDistance;

RobotSpec Jackal() {
  return RobotSpec{};
}  // 0.508 x 0.43, 1 m/s ...

TEST(Dwa, WindowBounds) {
  // From (0.5 m/s, 0.2 rad/s), one 0.1 s period at 1 m/s^2 and 3 rad/s^2.
  const Window w = DynamicWindow(0.5, 0.2, Jackal(), 0.1, 0.0);
  EXPECT_DOUBLE_EQ(w.v_lo, 0.4);
  EXPECT_DOUBLE_EQ(w.v_hi, 0.6);
  EXPECT_NEAR(w.omega_lo, -0.1, 1e-12);
  EXPECT_NEAR(w.omega_hi, 0.5, 1e-12);
  // Clipped by the limits and by no reversing.
  const Window at_rest = DynamicWindow(0.0, 1.4, Jackal(), 0.1, 0.0);
  EXPECT_DOUBLE_EQ(at_rest.v_lo, 0.0);
  EXPECT_DOUBLE_EQ(at_rest.v_hi, 0.1);
  EXPECT_DOUBLE_EQ(at_rest.omega_hi, 1.5);
  EXPECT_NEAR(at_rest.omega_lo, 1.1, 1e-12);
}

TEST(Dwa, ArcEndPose) {
  // v = 1, omega = 0.5 for 2 s: a circle of radius 2 turned by 1 rad.
  const FootprintPose p = ArcPose(1.0, 0.5, 2.0);
  EXPECT_NEAR(p.x, 2.0 * std::sin(1.0), 1e-12);
  EXPECT_NEAR(p.y, 2.0 * (1.0 - std::cos(1.0)), 1e-12);
  EXPECT_NEAR(p.yaw, 1.0, 1e-12);
  const FootprintPose straight = ArcPose(0.8, 0.0, 1.5);
  EXPECT_NEAR(straight.x, 1.2, 1e-12);
  EXPECT_EQ(straight.y, 0.0);
  const FootprintPose spin = ArcPose(0.0, -1.0, 0.5);
  EXPECT_NEAR(spin.x, 0.0, 1e-12);
  EXPECT_NEAR(spin.yaw, -0.5, 1e-12);
}

TEST(Dwa, FootprintDistances) {
  const FootprintPose at{1.0, 2.0, std::numbers::pi / 2};  // Facing +y.
  // Half extents 0.254 (along +y now) by 0.215 (along x).
  EXPECT_NEAR(FootprintPointDistance(at, 0.254, 0.215, {1.0, 3.0}), 1.0 - 0.254,
              1e-12);
  EXPECT_NEAR(FootprintPointDistance(at, 0.254, 0.215, {2.0, 2.0}), 1.0 - 0.215,
              1e-12);
  EXPECT_NEAR(
      FootprintPointDistance(at, 0.254, 0.215, {1.215 + 0.3, 2.254 + 0.4}), 0.5,
      1e-12);
  EXPECT_EQ(FootprintPointDistance(at, 0.254, 0.215, {1.1, 2.1}), 0.0);
  EXPECT_NEAR(FootprintCircleDistance({0, 0, 0}, 0.254, 0.215, {2.0, 0.0}, 0.5),
              2.0 - 0.254 - 0.5, 1e-12);
  const std::vector<Vector2d> square = {
      {1, -0.5}, {2, -0.5}, {2, 0.5}, {1, 0.5}};
  EXPECT_NEAR(FootprintPolygonDistance({0, 0, 0}, 0.254, 0.215, square),
              1 - 0.254, 1e-12);
  EXPECT_EQ(FootprintPolygonDistance({1.5, 0, 0}, 0.254, 0.215, square), 0.0);
}

TEST(Dwa, ClearanceOfAnArcPastAPoint) {
  // A straight arc at 1 m/s past a point 0.5 m to the side at x = 1: the
  // grown footprint (half width 0.215 + 0.05) passes it 0.235 m away.
  DwaConfig config;
  config.v_samples = 1;
  config.omega_samples = 1;
  const PointObstacleField side({Vector2d(1.0, 0.5)});
  const DwaDecision d =
      Decide(config, Jackal(), 1.0, 0.0, 0.0, {5, 0}, 0.5, side);
  ASSERT_EQ(d.candidates.size(), 1u);
  EXPECT_NEAR(d.candidates[0].clearance, 0.5 - 0.215 - 0.05, 1e-9);
  EXPECT_LT(d.candidates[0].collision_time, 0.0);
  // A point straight ahead at 1.5 m: the grown front (0.304) touches it once
  // the centre passes 1.196 m, so the first roll-out sample in contact is
  // t = 1.2 s and the arc is known free for 1.1 m. Holding 1 m/s for the
  // 0.1 s control period and braking at 1 m/s^2 takes 0.1 + 0.5 = 0.6 m:
  // admissible.
  const PointObstacleField ahead({Vector2d(1.5, 0.0)});
  // From 1 m/s with a 0.1 s period the window is [0.9, 1.0]; two samples.
  config.v_samples = 2;
  const DwaDecision e =
      Decide(config, Jackal(), 1.0, 0.0, 0.1, {5, 0}, 0.5, ahead);
  ASSERT_EQ(e.candidates.size(), 2u);
  ASSERT_DOUBLE_EQ(e.candidates[1].v, 1.0);
  EXPECT_NEAR(e.candidates[1].collision_time, 1.2, 1e-9);
  EXPECT_EQ(e.candidates[1].rejection, Rejection::kNone);
  // At 0.9 m contact comes at t = 0.6 s for 1 m/s (free for 0.5 m < 0.6
  // m: rejected) and at t = 0.7 s for 0.9 m/s (free for 0.54 m; needs
  // 0.09 + 0.405 = 0.495 m: admissible).
  const PointObstacleField close({Vector2d(0.9, 0.0)});
  const DwaDecision f =
      Decide(config, Jackal(), 1.0, 0.0, 0.1, {5, 0}, 0.5, close);
  EXPECT_NEAR(f.candidates[1].collision_time, 0.6, 1e-9);
  EXPECT_EQ(f.candidates[1].rejection, Rejection::kCollision);
  EXPECT_NEAR(f.candidates[0].collision_time, 0.7, 1e-9);
  EXPECT_EQ(f.candidates[0].rejection, Rejection::kNone);
  EXPECT_EQ(f.rejected_collision, 1);
  // At 0.5 m nothing in the window can stop in time: turn in place.
  const PointObstacleField closer({Vector2d(0.5, 0.0)});
  const DwaDecision g =
      Decide(config, Jackal(), 1.0, 0.0, 0.1, {5, 0}, 0.5, closer);
  EXPECT_EQ(g.rejected_collision, 2);
  EXPECT_EQ(g.mode, "no_admissible_arc");
  EXPECT_EQ(g.action.v, 0.0);
  EXPECT_NE(g.action.omega, 0.0);
}

TEST(Dwa, ChoosesAmongThreeCandidates) {
  // At 0.5 m/s the window holds v = 0.5 (one sample) and omega in
  // {-0.3, 0, 0.3}. Goal at (5, 2). Heading at each arc's end (t = 2 s), by
  // hand: omega 0.3 ends at (0.941, 0.291) facing 0.6 rad, the goal bears
  // 0.398 rad from there: h = 1 - 0.202 / pi = 0.936; omega 0 ends at
  // (1, 0): h = 1 - 0.464 / pi = 0.852; omega -0.3: h = 0.646.
  DwaConfig config;
  config.v_samples = 1;
  config.omega_samples = 3;
  config.heading_weight = 1.0;
  config.velocity_weight = 1.0;
  config.clearance_weight = 1.0;
  const PointObstacleField none({Vector2d(50, 50)});
  DwaDecision d = Decide(config, Jackal(), 0.5, 0.0, 0.1, {5, 2}, 0.5, none);
  ASSERT_EQ(d.candidates.size(), 3u);
  EXPECT_NEAR(d.candidates[2].omega, 0.3, 1e-12);
  const double r = 0.5 / 0.3;
  const double end_x = r * std::sin(0.6);
  const double end_y = r * (1 - std::cos(0.6));
  EXPECT_NEAR(
      d.CriticValue(2, "heading"),
      1 - std::abs(std::atan2(2 - end_y, 5 - end_x) - 0.6) / std::numbers::pi,
      1e-9);
  EXPECT_NEAR(d.CriticValue(1, "heading"),
              1 - std::atan2(2.0, 4.0) / std::numbers::pi, 1e-9);
  EXPECT_EQ(d.best, 2);
  EXPECT_NEAR(d.action.omega, 0.3, 1e-12);
  // A tree on the left arc's way: that arc's clearance collapses. With the
  // clearance weight high the choice moves away from the left arc; with
  // heading alone the left one (still admissible) wins.
  const PointObstacleField tree({Vector2d(1.2, 0.62)});
  config.clearance_weight = 5.0;
  d = Decide(config, Jackal(), 0.5, 0.0, 0.1, {5, 2}, 0.5, tree);
  ASSERT_EQ(d.candidates[2].rejection, Rejection::kNone);
  EXPECT_LT(d.candidates[2].clearance, d.candidates[1].clearance);
  // Scores by hand: each term over its sum across the three arcs.
  double sum_h = 0, sum_c = 0;
  for (size_t i = 0; i < d.candidates.size(); ++i) {
    sum_h += d.CriticValue(i, "heading");
    sum_c += d.candidates[i].clearance;
  }
  int expected = 0;
  double top = -1.0;
  for (int i = 0; i < 3; ++i) {
    const Candidate& c = d.candidates[i];
    const double score = d.CriticValue(i, "heading") / sum_h +
                         5.0 * c.clearance / sum_c + 1.0 / 3.0;
    EXPECT_NEAR(c.score, score, 1e-9);
    if (score > top) {
      top = score;
      expected = i;
    }
  }
  EXPECT_EQ(d.best, expected);
  EXPECT_NE(d.best, 2);
  config.clearance_weight = 0.0;
  EXPECT_EQ(Decide(config, Jackal(), 0.5, 0.0, 0.1, {5, 2}, 0.5, tree).best, 2);
}

TEST(Dwa, StopsAtTheGoal) {
  const PointObstacleField none({});
  const DwaDecision d =
      Decide(DwaConfig{}, Jackal(), 0.5, 0.0, 0.1, {0.3, 0.1}, 0.5, none);
  EXPECT_EQ(d.mode, "at_goal");
  EXPECT_EQ(d.action.v, 0.0);
  EXPECT_EQ(d.action.omega, 0.0);
}

// A rendered wall `distance` metres ahead of the camera.
struct WallView {
  Scenario scenario;
  CameraFrame frame;
  cv::Mat mask;
};

WallView RenderWall(double distance) {
  nlohmann::json j = testing::EmptyArena(40.0, 40.0);
  j["arena"]["walls"] = false;
  j["obstacles"] = {{{"shape", "box"},
                     {"center", {5.0 + 0.2 + distance + 0.25, 20.0}},
                     {"size", {0.5, 30.0}},
                     {"height", 2.0},
                     {"class", "wall"}}};
  WallView view{testing::ScenarioFromJson(j.dump()), {}, {}};
  const TerrainMap terrain(view.scenario);
  const World world(view.scenario, {5.0, 20.0, 0.0});
  CameraRenderer renderer{view.scenario.camera};
  renderer.Render(world, terrain, &view.frame);
  view.mask = NavigabilityMask(view.frame.labels, view.scenario.navigable);
  return view;
}

TEST(ImageObstacles, AWallAtThreeMetresGivesPointsAtThreeMetres) {
  const WallView view = RenderWall(3.0);
  const CameraModel camera(view.scenario.camera);
  const auto points = idwa::ImageObstaclePoints(VisualHorizon(view.mask),
                                                view.frame.depth, camera);
  ASSERT_GT(points.size(), 50u);
  double y_lo = 1e9, y_hi = -1e9;
  for (const Vector2d& p : points) {
    EXPECT_NEAR(p.x(), 0.2 + 3.0, 0.01);  // The face, in the body frame.
    y_lo = std::min(y_lo, p.y());
    y_hi = std::max(y_hi, p.y());
  }
  // Across the field of view: +-3 tan(34.7 deg) = +-2.08 m at the face.
  EXPECT_NEAR(y_hi, 3.0 * std::tan(34.7 * std::numbers::pi / 180), 0.05);
  EXPECT_NEAR(y_lo, -3.0 * std::tan(34.7 * std::numbers::pi / 180), 0.05);
}

TEST(ImageObstacles, SyntheticMaskAndDepth) {
  // Hand-made: ground below row 300, the pixel above it at optical depth
  // that puts it 3 m ahead of the camera along its own ray.
  const CameraModel camera{CameraSpec{}};
  cv::Mat mask(480, 640, CV_8U, cv::Scalar(0));
  mask.rowRange(300, 480).setTo(255);
  cv::Mat depth(480, 640, CV_32F, cv::Scalar(0));
  for (int u = 0; u < 640; ++u) {
    const Eigen::Vector3d ray = camera.RayInBody(u + 0.5, 299.5);
    depth.at<float>(299, u) = static_cast<float>(3.0 / ray.x());
  }
  const auto points =
      idwa::ImageObstaclePoints(VisualHorizon(mask), depth, camera);
  ASSERT_FALSE(points.empty());
  for (const Vector2d& p : points) {
    EXPECT_NEAR(p.x(), 0.2 + 3.0, 1e-4);
  }
}

TEST(ImageObstacles, NothingBeyondTheDepthRangeIsSeen) {
  const WallView view = RenderWall(8.0);  // depth_range is 6 m.
  const CameraModel camera(view.scenario.camera);
  EXPECT_TRUE(idwa::ImageObstaclePoints(VisualHorizon(view.mask),
                                        view.frame.depth, camera)
                  .empty());
}

}  // namespace
}  // namespace povbench::dwa

namespace povbench::dwa {
namespace {

using motion::FootprintPolygonDistance;

// Brute force: the distance between the rectangle's and the polygon's
// boundaries by dense sampling, 0 when a sample of one lies inside the
// other.
double BruteForce(const FootprintPose& pose, double hx, double hy,
                  const std::vector<Vector2d>& polygon) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  auto world = [&](double x, double y) {
    return Vector2d(pose.x + c * x - s * y, pose.y + s * x + c * y);
  };
  std::vector<Vector2d> rect_samples, poly_samples;
  const Vector2d corners[4] = {world(-hx, -hy), world(hx, -hy), world(hx, hy),
                               world(-hx, hy)};
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 200; ++i) {
      rect_samples.push_back(corners[k] +
                             (corners[(k + 1) % 4] - corners[k]) * i / 200.0);
    }
  }
  for (size_t k = 0; k < polygon.size(); ++k) {
    for (int i = 0; i < 200; ++i) {
      poly_samples.push_back(polygon[k] +
                             (polygon[(k + 1) % polygon.size()] - polygon[k]) *
                                 i / 200.0);
    }
  }
  auto inside_poly = [&](const Vector2d& p) {
    for (size_t k = 0; k < polygon.size(); ++k) {
      const Vector2d e = polygon[(k + 1) % polygon.size()] - polygon[k];
      const Vector2d d = p - polygon[k];
      if (e.x() * d.y() - e.y() * d.x() < 0)
        return false;
    }
    return true;
  };
  auto inside_rect = [&](const Vector2d& p) {
    const Vector2d d = p - Vector2d(pose.x, pose.y);
    return std::abs(c * d.x() + s * d.y()) <= hx &&
           std::abs(-s * d.x() + c * d.y()) <= hy;
  };
  double best = 1e9;
  for (const Vector2d& a : rect_samples) {
    if (inside_poly(a))
      return 0.0;
    for (const Vector2d& b : poly_samples)
      best = std::min(best, (a - b).norm());
  }
  for (const Vector2d& b : poly_samples) {
    if (inside_rect(b))
      return 0.0;
  }
  return best;
}

TEST(Dwa, PolygonDistanceAgreesWithBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    // A random rotated box (CCW), as Box2D hands them over.
    const Vector2d centre(1.5 * u(rng), 1.5 * u(rng));
    const double a = 0.1 + 0.4 * std::abs(u(rng)),
                 b = 0.1 + 0.4 * std::abs(u(rng));
    const double yaw = 3.0 * u(rng);
    std::vector<Vector2d> box;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      box.push_back(centre +
                    Vector2d(std::cos(yaw) * sx * a - std::sin(yaw) * sy * b,
                             std::sin(yaw) * sx * a + std::cos(yaw) * sy * b));
    }
    const FootprintPose pose{0.3 * u(rng), 0.3 * u(rng), 3.0 * u(rng)};
    const double exact = FootprintPolygonDistance(pose, 0.254, 0.215, box);
    const double brute = BruteForce(pose, 0.254, 0.215, box);
    ASSERT_NEAR(exact, brute, 0.01) << trial;
  }
}

}  // namespace
}  // namespace povbench::dwa
