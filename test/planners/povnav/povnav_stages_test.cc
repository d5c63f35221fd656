// POVNav stage by stage on hand-made inputs with hand-computed answers.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "planners/povnav/features.h"
#include "planners/povnav/free_space.h"
#include "planners/povnav/goal_corridor.h"
#include "planners/povnav/hog.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/pareto.h"
#include "planners/povnav/pog.h"
#include "planners/povnav/servo.h"
#include "planners/povnav/visual_path.h"
#include "planners/vision/horizon.h"
#include "world/sensors/camera_model.h"

namespace povbench::povnav {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

cv::Mat MaskFromRows(const std::vector<std::string>& rows) {
  cv::Mat mask(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()),
               CV_8U);
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      mask.at<uint8_t>(v, u) = rows[v][u] == '#' ? 255 : 0;
    }
  }
  return mask;
}

TEST(Horizon, IslandAndOverhang) {
  // '#' navigable, '.' not. Column 1-2 have an island at row 1 above a
  // non-navigable row; column 2's obstacle overhangs from the row above
  // the bottom two; column 7 is blocked at the bottom.
  const cv::Mat mask = MaskFromRows({
      "........",
      ".##.....",
      "....##..",
      "##.####.",
      "########",
      "#######.",
  });
  const std::vector<int> psi = VisualHorizon(mask);
  const std::vector<int> expected = {3, 3, 4, 3, 2, 2, 3, 6};
  EXPECT_EQ(psi, expected);
  const cv::Mat in = NavigabilityImage(psi, mask.rows);
  EXPECT_EQ(in.at<uint8_t>(1, 1), 0) << "the island is not in I^N";
  EXPECT_EQ(in.at<uint8_t>(3, 2), 0) << "behind the overhang";
  EXPECT_EQ(in.at<uint8_t>(4, 2), 255);
  EXPECT_EQ(in.at<uint8_t>(4, 7), 0) << "column 7 is closed at the bottom";
  EXPECT_EQ(cv::countNonZero(in), 3 + 3 + 2 + 3 + 4 + 4 + 3 + 0);
}

TEST(Horizon, FullyNavigableAndBlocked) {
  EXPECT_EQ(VisualHorizon(cv::Mat(4, 3, CV_8U, cv::Scalar(255))),
            (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(VisualHorizon(cv::Mat(4, 3, CV_8U, cv::Scalar(0))),
            (std::vector<int>{4, 4, 4}));
}

// The POG of a bearing, in image coordinates of a 640 x 480 image.
Vector2d PogImage(double theta) {
  const PlanningFrame frame = PlanningFrame::BottomCentre(640, 480);
  return frame.ToImagePoint(PeripheralOpticGoal(theta, frame).point);
}

void ExpectImagePoint(double theta, double u, double v) {
  const Vector2d p = PogImage(theta);
  EXPECT_NEAR(p.x(), u, 1e-9) << "theta " << theta;
  EXPECT_NEAR(p.y(), v, 1e-9) << "theta " << theta;
}

TEST(Pog, MapsBearingsOntoTheBorder) {
  const double corner = std::atan(320.0 / 480.0);  // atan(W / 2H)
  ExpectImagePoint(0.0, 320.0, 0.0);
  // Top border: p_y = H tan(theta) to the left of the centre.
  const double ten = 10.0 * kPi / 180.0;
  ExpectImagePoint(ten, 320.0 - 480.0 * std::tan(ten), 0.0);
  ExpectImagePoint(-ten, 320.0 + 480.0 * std::tan(ten), 0.0);
  // The top corners.
  ExpectImagePoint(corner, 0.0, 0.0);
  ExpectImagePoint(-corner, 640.0, 0.0);
  // Side borders: p_x = (W/2) / tan(theta).
  ExpectImagePoint(1.2, 0.0, 480.0 - 320.0 / std::tan(1.2));
  ExpectImagePoint(-1.2, 640.0, 480.0 - 320.0 / std::tan(1.2));
  // +-pi/2: the bottom corners.
  ExpectImagePoint(kPi / 2, 0.0, 480.0);
  ExpectImagePoint(-kPi / 2, 640.0, 480.0);
  // Bottom border, halfway from the corner to the centre at 3 pi / 4.
  ExpectImagePoint(3 * kPi / 4, 160.0, 480.0);
  ExpectImagePoint(-3 * kPi / 4, 480.0, 480.0);
  ExpectImagePoint(kPi, 320.0, 480.0);
  ExpectImagePoint(-kPi, 320.0, 480.0);
  const PlanningFrame frame = PlanningFrame::BottomCentre(640, 480);
  EXPECT_DOUBLE_EQ(PeripheralOpticGoal(kPi, frame).angle, kPi / 2);
  EXPECT_DOUBLE_EQ(PeripheralOpticGoal(-kPi, frame).angle, -kPi / 2);
  EXPECT_TRUE(PeripheralOpticGoal(3 * kPi / 4, frame).behind);
  EXPECT_FALSE(PeripheralOpticGoal(kPi / 2, frame).behind);
  EXPECT_DOUBLE_EQ(PeripheralOpticGoal(0.3, frame).angle, 0.3);
}

TEST(Pog, ContinuousAndFiniteOverEveryBearing) {
  Vector2d previous = PogImage(-kPi);
  for (int i = 1; i <= 100000; ++i) {
    const double theta = -kPi + 2 * kPi * i / 100000;
    const Vector2d p = PogImage(theta);
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()));
    const bool on_border =
        std::abs(p.x()) < 1e-9 || std::abs(p.x() - 640) < 1e-9 ||
        std::abs(p.y()) < 1e-9 || std::abs(p.y() - 480) < 1e-9;
    ASSERT_TRUE(on_border) << theta;
    // Adjacent bearings map to nearby border points (no jumps).
    ASSERT_LT((p - previous).norm(), 1.0) << theta;
    previous = p;
  }
}

TEST(Objectives, DeviationAndDistance) {
  EXPECT_NEAR(Deviation({100, 100}, 0.0), kPi / 4, 1e-12);
  EXPECT_NEAR(Deviation({100, -100}, kPi / 4), kPi / 2, 1e-12);
  // Wrapped: angle(p) ~ +179 deg vs goal -179 deg is 2 deg apart.
  const double a = 179.0 * kPi / 180;
  EXPECT_NEAR(Deviation({std::cos(a), std::sin(a)}, -a), 2.0 * kPi / 180, 1e-9);
  EXPECT_DOUBLE_EQ(Distance({3, 4}), 5.0);
}

std::vector<size_t> BruteForcePareto(const std::vector<Objectives>& points) {
  std::vector<size_t> front;
  for (size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < points.size() && !dominated; ++j) {
      dominated = points[j].f1 <= points[i].f1 &&
                  points[j].f2 >= points[i].f2 &&
                  (points[j].f1 < points[i].f1 || points[j].f2 > points[i].f2);
    }
    if (!dominated) {
      front.push_back(i);
    }
  }
  return front;
}

TEST(Pareto, SmallHorizonByHand) {
  // A(0.1,100) B(0.2,150) C(0.2,120) D(0.3,140) E(0.5,200) F(0.05,50)
  // G = E, H(0.6,200). C is beaten by B (same f1), D by B, H by E (same
  // f2); E and G are equal, so neither dominates the other.
  const std::vector<Objectives> points = {{0.1, 100}, {0.2, 150}, {0.2, 120},
                                          {0.3, 140}, {0.5, 200}, {0.05, 50},
                                          {0.5, 200}, {0.6, 200}};
  EXPECT_EQ(ParetoOptimal(points), (std::vector<size_t>{0, 1, 4, 5, 6}));
}

TEST(Pareto, AgreesWithBruteForceOnRandomHorizons) {
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 200);
    // Coarse values so that ties in one or both objectives are common.
    const int levels = trial % 2 == 0 ? 10 : 1000;
    std::vector<Objectives> points(n);
    for (Objectives& p : points) {
      p.f1 = static_cast<double>(rng() % levels) / levels;
      p.f2 = static_cast<double>(rng() % levels);
    }
    ASSERT_EQ(ParetoOptimal(points), BruteForcePareto(points)) << trial;
  }
  EXPECT_TRUE(ParetoOptimal({}).empty());
}

TEST(Hog, TheWeightsDecide) {
  // POG at (480, 100). Costs by hand: w1 |angle(p) - angle(pog)| / pi +
  // w2 |pog - p| / 800 (the diagonal of 640 x 480).
  const Vector2d pog(480, 100);
  const double goal = std::atan2(100.0, 480.0);
  std::vector<HorizonPixel> pixels;
  for (const Vector2d& p :
       {Vector2d(300, 0), Vector2d(470, 200), Vector2d(200, 40)}) {
    HorizonPixel h;
    h.p = p;
    h.f1 = std::abs(std::atan2(p.y(), p.x()) - goal);
    h.f2 = p.norm();
    pixels.push_back(h);
  }
  auto cost = [&](size_t i, double w1, double w2) {
    return w1 * pixels[i].f1 / kPi + w2 * (pog - pixels[i].p).norm() / 800.0;
  };
  const std::vector<size_t> all = {0, 1, 2};
  for (const auto& [w1, w2] : {std::pair{1.0, 1.0}, std::pair{1.0, 0.0},
                               std::pair{10.0, 1.0}, std::pair{0.0, 1.0}}) {
    size_t expected = 0;
    for (size_t i : all) {
      if (cost(i, w1, w2) < cost(expected, w1, w2))
        expected = i;
    }
    EXPECT_EQ(SelectHog(pixels, all, pog, 800.0, {w1, w2}), expected)
        << w1 << " " << w2;
  }
  // By hand: (1, 1) picks pixel 1 (0.063 + 0.126), (1, 0) and (10, 1)
  // pick pixel 2 (the smallest deviation).
  EXPECT_EQ(SelectHog(pixels, all, pog, 800.0, {1, 1}), 1u);
  EXPECT_EQ(SelectHog(pixels, all, pog, 800.0, {1, 0}), 2u);
  EXPECT_EQ(SelectHog(pixels, all, pog, 800.0, {10, 1}), 2u);
  EXPECT_FALSE(SelectHog(pixels, {}, pog, 800.0, {1, 1}).has_value());
}

// I^N of a 640 x 480 image: ground up to row 200, and a block across the
// middle columns 250..390 whose bottom is at row 360.
std::vector<int> BlockedHorizon() {
  std::vector<int> psi(640, 200);
  for (int u = 250; u <= 390; ++u) {
    psi[u] = 361;
  }
  return psi;
}

TEST(VisualPath, BendsAroundABlockAndKeepsTheFootprintClear) {
  const CameraModel camera{CameraSpec{}};
  const RowClearance clearance = FootprintClearance(camera, 0.43, 0.1);
  const std::vector<int>& half = clearance.obstacle;
  const std::vector<int> psi = BlockedHorizon();
  const PlanningFrame frame = PlanningFrame::BottomCentre(640, 480);
  FreeSpace free;
  free.Compute(psi, 480, clearance, frame.u_s, 3);
  ASSERT_FALSE(free.blocked());
  EXPECT_EQ(free.start_column(), 320);
  // A HOG far up on the left of the block.
  ASSERT_TRUE(free.Reachable(200, 120));
  const auto path = PlanVisualPath(free, frame, 120, 200, half);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->rows.front(), 479);
  ASSERT_EQ(path->rows.back(), 200);
  EXPECT_EQ(path->columns.front(), 320);
  EXPECT_EQ(path->columns.back(), 120);
  const cv::Mat in = NavigabilityImage(psi, 480);
  bool bent = false;
  for (size_t i = 0; i < path->rows.size(); ++i) {
    const int v = path->rows[i];
    const int c = path->columns[i];
    // The footprint's half width (with margin) about the path is all I^N,
    // and the footprint alone stays inside the image.
    ASSERT_GE(c - clearance.body[v], 0) << "row " << v;
    ASSERT_LE(c + clearance.body[v], 639) << "row " << v;
    for (int u = std::max(0, c - half[v]); u <= std::min(639, c + half[v]);
         ++u) {
      ASSERT_EQ(in.at<uint8_t>(v, u), 255) << "row " << v << " col " << u;
    }
    if (i > 0) {
      ASSERT_LE(std::abs(c - path->columns[i - 1]), 3);
    }
    // The straight line from p^s to the HOG would cross the block.
    const double straight =
        320 + (120.5 - 320) * (480 - (v + 0.5)) / (480 - 200.5);
    bent = bent || std::abs(c - straight) > 20;
  }
  EXPECT_TRUE(bent);
}

TEST(VisualPath, BlockedWhenAnObstacleSitsAtTheBottom) {
  const CameraModel camera{CameraSpec{}};
  const RowClearance clearance = FootprintClearance(camera, 0.43, 0.1);
  std::vector<int> psi(640, 200);
  for (int u = 300; u <= 340; ++u) {
    psi[u] = 480;  // Not even the bottom pixel is navigable.
  }
  FreeSpace free;
  free.Compute(psi, 480, clearance, 320.0, 3);
  EXPECT_TRUE(free.blocked());
  EXPECT_FALSE(free.Reachable(300, 100));
  // A narrow side obstacle near the start: the start moves to the nearest
  // free column of its run.
  psi.assign(640, 200);
  for (int u = 0; u <= 200; ++u) {
    psi[u] = 480;
  }
  free.Compute(psi, 480, clearance, 320.0, 3);
  ASSERT_FALSE(free.blocked());
  EXPECT_EQ(free.start_column(), 201 + clearance.obstacle[479]);
}

// The final-approach corridor on a 40 x 100 image whose ground reaches row
// 20 everywhere, from the bottom row at column 20 (pixel centre 20.5 is
// not used: the segment starts at start_u itself). Rows of the segment to
// (u, v): centre(r) = 20 + (99 - r) / (99 - v) * (u + 0.5 - 20).
TEST(GoalCorridor, ClearBlockedAndAtTheBorders) {
  constexpr int kHeight = 100;
  std::vector<int> psi(40, 20);
  const std::vector<int> half2(kHeight, 2);
  EXPECT_TRUE(CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 10, 30));
  // Above the horizon is not ground, nor is a goal outside the image.
  EXPECT_FALSE(CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 10, 19));
  EXPECT_FALSE(CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 40, 30));
  EXPECT_FALSE(
      CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 10, kHeight));
  // A post over columns 14..16 standing up to row 89. At row 89 the centre
  // is 20 - 10/69 * 9.5 = 18.62, so the corridor spans columns 16..20 and
  // meets it, though the goal pixel itself is on open ground.
  for (int u = 14; u <= 16; ++u) {
    psi[u] = 90;
  }
  EXPECT_FALSE(CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 10, 30));
  // The same post beside a corridor to the right (columns >= 18) is no
  // obstacle to it.
  EXPECT_TRUE(CorridorOnNavigableGround(psi, kHeight, half2, 20.0, 30, 30));
  // A half width of 5 beside the image border: columns beyond it are unseen
  // and ignored, as FreeSpace ignores them.
  const std::vector<int> half5(kHeight, 5);
  std::vector<int> open(40, 20);
  EXPECT_TRUE(CorridorOnNavigableGround(open, kHeight, half5, 1.0, 1, 30));
  open[0] = 50;  // but a seen column at the border still counts
  EXPECT_FALSE(CorridorOnNavigableGround(open, kHeight, half5, 1.0, 1, 30));
}

TEST(Features, ProximityOnAKnownShape) {
  const PlanningFrame frame = PlanningFrame::BottomCentre(640, 480);
  std::vector<int> psi(640, 200);
  psi[400] = 300;
  int closest = -1;
  // Column 400's horizon pixel centre is (400.5, 300.5): p = (179.5, -80.5).
  EXPECT_NEAR(Proximity(psi, frame, &closest), std::hypot(179.5, 80.5), 1e-9);
  EXPECT_EQ(closest, 400);
  // A column closed at the bottom has its horizon at the bottom edge.
  psi[330] = 480;
  EXPECT_NEAR(Proximity(psi, frame, &closest), 10.5, 1e-9);
  EXPECT_EQ(closest, 330);
}

TEST(Features, AlignmentOfTheLookaheadPoint) {
  const PlanningFrame frame = PlanningFrame::BottomCentre(640, 480);
  VisualPath path;
  path.points.emplace_back(320, 480);
  for (int v = 479; v >= 200; --v) {
    const int c = 320 + (479 - v) / 4;  // Drifting right.
    path.rows.push_back(v);
    path.columns.push_back(c);
    path.points.emplace_back(c + 0.5, v + 0.5);
  }
  // Row 300: column 320 + 179 / 4 = 364; p = (480 - 300.5, 320 - 364.5).
  Vector2d at;
  EXPECT_NEAR(Alignment(path, frame, 300, nullptr, &at),
              std::atan2(-44.5, 179.5), 1e-12);
  EXPECT_EQ(at, Vector2d(364.5, 300.5));
  // A look-ahead above the HOG falls back to the HOG (row 200, col 389).
  EXPECT_NEAR(Alignment(path, frame, 100), std::atan2(320 - 389.5, 279.5),
              1e-12);
}

TEST(Servo, OutputsAtKnownErrors) {
  ServoGains g;  // lambda0 220, stop 50, phi_stop 1.5, kp 1.5, kd 0.2, tau 0.2
  VisualServo servo(g);
  Action a = servo.Step(300, 0.0, 0.1);
  EXPECT_DOUBLE_EQ(a.v, 1.0);
  EXPECT_DOUBLE_EQ(a.omega, 0.0);
  servo.Reset();
  a = servo.Step(135, 0.0, 0.1);
  EXPECT_NEAR(a.v, (135.0 - 50.0) / 170.0, 1e-12);
  servo.Reset();
  EXPECT_DOUBLE_EQ(servo.Step(40, 0.0, 0.1).v, 0.0);
  servo.Reset();
  a = servo.Step(300, 0.3, 0.1);  // First step: no derivative yet.
  EXPECT_NEAR(a.v, 1.0 - 0.3 / 1.5, 1e-12);
  EXPECT_NEAR(a.omega, 1.5 * 0.3, 1e-12);
  a = servo.Step(300, 0.4, 0.1);
  // dphi/dt = 1 rad/s, filtered by dt / (tau + dt) = 1/3.
  EXPECT_NEAR(servo.derivative(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.omega, 1.5 * 0.4 + 0.2 / 3.0, 1e-12);
  EXPECT_NEAR(a.v, 1.0 - 0.4 / 1.5, 1e-12);
  a = servo.Step(300, 2.0, 0.1);
  EXPECT_DOUBLE_EQ(a.omega, 1.5);  // Saturated.
  EXPECT_DOUBLE_EQ(a.v, 0.0);
  a = servo.Step(300, -2.0, 0.1);
  EXPECT_DOUBLE_EQ(a.omega, -1.5);
}

}  // namespace
}  // namespace povbench::povnav

#include "planners/povnav/povnav_planner.h"

namespace povbench::povnav {
namespace {

// The whole planner, every variant, on hand-made masks and goals at the
// bearings where a careless POG divides by zero (run under UBSan too).
TEST(PovNav, ActsOnEveryBearingWithoutFaults) {
  const CameraModel camera{CameraSpec{}};
  const PlannerContext context{camera, RobotSpec{}, 0.1};
  std::vector<cv::Mat> masks;
  masks.emplace_back(480, 640, CV_8U, cv::Scalar(255));  // Open ground.
  masks.emplace_back(480, 640, CV_8U, cv::Scalar(0));    // Blocked.
  cv::Mat block(480, 640, CV_8U, cv::Scalar(255));
  block(cv::Rect(250, 0, 140, 360)).setTo(0);  // A block ahead.
  block.rowRange(0, 160).setTo(0);             // Sky.
  masks.push_back(block);
  const double pi = std::numbers::pi;
  const double corner = std::atan(320.0 / 480.0);
  for (const char* variant : {"full", "no_pareto", "pog", "hog_direct"}) {
    for (const cv::Mat& mask : masks) {
      PovNavPlanner planner(
          PovNavConfig::Table().FromJson({{"variant", variant}}), context);
      for (double theta : {0.0, 10 * pi / 180, -10 * pi / 180, corner, -corner,
                           pi / 2, -pi / 2, 3 * pi / 4, -3 * pi / 4, pi, -pi}) {
        Observation o;
        o.camera = &camera;
        o.mask = mask;
        o.goal_body = 8.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
        PlannerTrace trace;
        const Action a = planner.Act(o, &trace);
        ASSERT_TRUE(std::isfinite(a.v) && std::isfinite(a.omega))
            << variant << " theta " << theta;
        EXPECT_LE(std::abs(a.omega), 1.5 + 1e-12);
        EXPECT_GE(a.v, 0.0);
        if (std::abs(theta) > pi / 2) {
          EXPECT_EQ(a.v, 0.0) << "goal behind: turn in place";
          EXPECT_NE(a.omega, 0.0);
        }
      }
      // At the goal it stops.
      Observation o;
      o.camera = &camera;
      o.mask = mask;
      o.goal_body = {0.3, 0.1};
      const Action stop = planner.Act(o, nullptr);
      EXPECT_EQ(stop.v, 0.0);
      EXPECT_EQ(stop.omega, 0.0);
    }
  }
}

}  // namespace
}  // namespace povbench::povnav
