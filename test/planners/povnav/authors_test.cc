// povnav-authors (planners/povnav/authors/) stage by stage on hand-made
// masks with hand-computed answers, then the whole planner.
//
// The 40 x 30 masks have p^s = (20, 30); a pixel (u, v) is seen at
// dx = u + 0.5 - 20, dy = 30 - (v + 0.5) and angle atan2(dx, dy).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "planners/povnav/authors/authors_config.h"
#include "planners/povnav/authors/authors_hog.h"
#include "planners/povnav/authors/authors_path.h"
#include "planners/povnav/authors/authors_planner.h"
#include "planners/povnav/authors/authors_servo.h"
#include "planners/povnav/pog.h"
#include "world/sensors/camera_model.h"

namespace povbench::povnav::authors {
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

// A 40 x 30 navigable mask with the rectangle (u0..u1, v0..v1) blocked.
cv::Mat OpenWithBlock(int u0, int u1, int v0, int v1) {
  cv::Mat mask(30, 40, CV_8U, cv::Scalar(255));
  mask(cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1)).setTo(0);
  return mask;
}

TEST(AuthorsHog, NavigableAndAngles) {
  cv::Mat mask(2, 2, CV_8U, cv::Scalar(127));
  mask.at<uint8_t>(0, 1) = 128;
  EXPECT_FALSE(Navigable(mask, 0, 0));
  EXPECT_TRUE(Navigable(mask, 1, 0));
  EXPECT_FALSE(Navigable(mask, 2, 0)) << "outside the image";
  EXPECT_FALSE(Navigable(mask, -1, 0));
  const PlanningFrame frame = PlanningFrame::BottomCentre(40, 30);
  EXPECT_DOUBLE_EQ(ImageAngle(frame, 20, 0), 0.0);       // Straight up.
  EXPECT_DOUBLE_EQ(ImageAngle(frame, 40, 10), kPi / 4);  // Right, 20 up.
  EXPECT_DOUBLE_EQ(ImageAngle(frame, 0, 30), -kPi / 2);  // Bottom left.
}

TEST(AuthorsHog, OpenGroundTiesGoToTheLeft) {
  // Goal ahead: POG (20, 0), row 0, angle 0. Candidates need u - 10 >= 0
  // and u + 10 <= 39: u in [10, 29] on every row. Row 0 has no row term;
  // every other row costs >= 100. On row 0, u = 19 and u = 20 are seen at
  // dx = -0.5 and +0.5: equal f1 = atan(0.5 / 29.5), the leftmost wins.
  const cv::Mat open(30, 40, CV_8U, cv::Scalar(255));
  EXPECT_EQ(FindHog(open, {20, 0}, {}), cv::Point(19, 0));
}

TEST(AuthorsHog, ABlockAheadSendsItToTheNearerGapInAngle) {
  // Columns 17..21 blocked in rows 0..9. Row 0 (the POG's row) is
  // navigable on 0..16 and 22..39. Left of the block u <= 16 needs u + 10
  // >= 22: u in 12..16, nearest dx = 16.5 - 20 = -3.5. Right, u >= 22 needs
  // u - 10 <= 16: u in 22..26, nearest dx = 22.5 - 20 = +2.5. So (22, 0),
  // f1 = atan2(2.5, 29.5) = 0.0845, beating every lower row (>= 100).
  const cv::Mat mask = OpenWithBlock(17, 21, 0, 9);
  EXPECT_EQ(FindHog(mask, {20, 0}, {}), cv::Point(22, 0));
}

TEST(AuthorsHog, TheRowTermBeatsTheAngle) {
  // Goal at theta = -atan2(20, 18.5): the ray from p^s meets the right
  // border at p = (18.5, -20), image point (40, 11.5): pog_row 11, angle
  // atan2(20, 18.5) = 0.8245. Row 11 is blocked on columns 22..39, so its
  // only candidates are u = 10, 11 (u + 10 <= 21); the better, u = 11, is
  // seen at atan2(-8.5, 18.5) = -0.4305 on the far side: f1 = 1.2550.
  // Row 12's best is u = 29 at atan2(9.5, 17.5) = 0.4975: f1 = 0.3270, but
  // + w2 = 100 for the one row. Default weights: (11, 11).
  cv::Mat mask = OpenWithBlock(22, 39, 11, 11);
  const PlanningFrame frame = PlanningFrame::BottomCentre(40, 30);
  const Vector2d pog = frame.ToImagePoint(
      PeripheralOpticGoal(-std::atan2(20.0, 18.5), frame).point);
  ASSERT_NEAR(pog.x(), 40.0, 1e-9);
  ASSERT_NEAR(pog.y(), 11.5, 1e-9);
  EXPECT_EQ(FindHog(mask, pog, {}), cv::Point(11, 11));
  // With w2 = 0.1 a row costs 0.1: row 12's u = 29 costs 0.3270 + 0.1 =
  // 0.4270, row 10's u = 29 (atan2(9.5, 19.5) = 0.4535, f1 0.3710) 0.4710,
  // row 13's (atan2(9.5, 16.5) = 0.5226, f1 0.3019) 0.5019, and rows
  // farther gain less in f1 than they pay in rows: (29, 12).
  EXPECT_EQ(FindHog(mask, pog, {1.0, 0.1, 10}), cv::Point(29, 12));
}

TEST(AuthorsHog, NoCandidate) {
  // A corridor of columns 5..24 (20 px): a candidate needs u - 10 >= 5 and
  // u + 10 <= 24, i.e. 15 <= u <= 14: none. One column wider (5..25), u =
  // 15 is the only candidate column, and row 0 (the POG's) wins.
  cv::Mat corridor(30, 40, CV_8U, cv::Scalar(0));
  corridor.colRange(5, 25).setTo(255);
  EXPECT_FALSE(FindHog(corridor, {20, 0}, {}).has_value());
  corridor.col(25).setTo(255);
  EXPECT_EQ(FindHog(corridor, {20, 0}, {}), cv::Point(15, 0));
  EXPECT_FALSE(
      FindHog(cv::Mat(30, 40, CV_8U, cv::Scalar(0)), {20, 0}, {}).has_value());
  // An image narrower than the footprint (20 columns: u +- 10 never both
  // inside).
  EXPECT_FALSE(FindHog(cv::Mat(30, 20, CV_8U, cv::Scalar(255)), {10, 0}, {})
                   .has_value());
}

// The description's argmin, literally: every pixel in row-major order, the
// first of the smallest cost.
std::optional<cv::Point> RowMajorHog(const cv::Mat& mask, const Vector2d& pog,
                                     const HogParams& p) {
  const PlanningFrame frame = PlanningFrame::BottomCentre(mask.cols, mask.rows);
  const int pog_row =
      std::clamp(static_cast<int>(std::floor(pog.y())), 0, mask.rows - 1);
  std::optional<cv::Point> best;
  double best_cost = 0.0;
  for (int v = 0; v < mask.rows; ++v) {
    for (int u = 0; u < mask.cols; ++u) {
      if (!Navigable(mask, u, v) || !Navigable(mask, u - p.half_width, v) ||
          !Navigable(mask, u + p.half_width, v)) {
        continue;
      }
      const double f1 = std::abs(ImageAngle(frame, u + 0.5, v + 0.5) -
                                 ImageAngle(frame, pog.x(), pog.y()));
      const double cost = p.w1 * f1 + p.w2 * std::abs(pog_row - v);
      if (!best || cost < best_cost) {
        best = cv::Point(u, v);
        best_cost = cost;
      }
    }
  }
  return best;
}

TEST(AuthorsHog, AgreesWithTheRowMajorArgminOnRandomMasks) {
  // FindHog visits rows nearest the POG's first and stops early; it must
  // pick what the plain scan picks, ties included (w1 = 0 makes every
  // pixel of a row, and the rows d above and below the POG's, tie).
  std::mt19937 rng(7);
  const PlanningFrame frame = PlanningFrame::BottomCentre(40, 30);
  for (int trial = 0; trial < 400; ++trial) {
    cv::Mat mask(30, 40, CV_8U, cv::Scalar(255));
    for (int b = 0; b < 4; ++b) {
      const int u = rng() % 40;
      const int v = rng() % 30;
      mask(cv::Rect(u, v, std::min<int>(1 + rng() % 15, 40 - u),
                    std::min<int>(1 + rng() % 15, 30 - v)))
          .setTo(0);
    }
    const double theta = -kPi + 2 * kPi * (rng() % 1000) / 1000.0;
    const Vector2d pog =
        frame.ToImagePoint(PeripheralOpticGoal(theta, frame).point);
    const HogParams params{(trial % 3 == 0) ? 0.0 : 1.0,
                           (trial % 4 == 0) ? 0.0 : (trial % 2 ? 100.0 : 0.05),
                           1 + trial % 12};
    ASSERT_EQ(FindHog(mask, pog, params), RowMajorHog(mask, pog, params))
        << "trial " << trial;
  }
}

TEST(AuthorsPath, ExtrapolatesTowardTheStart) {
  // Open ground, HOG (5, 4), steps of 5, m = 1 per step. Each node is on
  // the line from the previous node's centre (x0, y0) toward (20, 30):
  // x = x0 + (r + 0.5 - y0) / (30 - y0) * (20 - x0), in column floor(x):
  //   row  9: 5.5 + 5 / 25.5 * 14.5 =  8.343 ->  8
  //   row 14: 8.5 + 5 / 20.5 * 11.5 = 11.305 -> 11
  //   row 19: 11.5 + 5 / 15.5 * 8.5 = 14.242 -> 14
  //   row 24: 14.5 + 5 / 10.5 * 5.5 = 17.119 -> 17
  //   row 29: 17.5 + 5 / 5.5 * 2.5  = 19.773 -> 19
  // and the side checks (x +- k, k <= 5) are all on open ground.
  const cv::Mat open(30, 40, CV_8U, cv::Scalar(255));
  const PlanningFrame frame = PlanningFrame::BottomCentre(40, 30);
  EXPECT_EQ(ExtrapolatedColumn(frame, {5, 4}, 9), 8);
  const AuthorsPath path = PlanPath(open, {5, 4}, {5, 1, MarchUnit::kSteps});
  const std::vector<cv::Point> expected = {{5, 4},   {8, 9},   {11, 14},
                                           {14, 19}, {17, 24}, {19, 29}};
  EXPECT_EQ(path.nodes, expected);
  EXPECT_EQ(path.guide(), cv::Point(19, 29));
}

TEST(AuthorsPath, SlideOrderIsRightThenLeft) {
  // Offset 8 at x = 20 on a row with column 12 blocked: 20 fails (20 - 8),
  // 21 passes (13, 29) and is tried before 19.
  cv::Mat row(1, 40, CV_8U, cv::Scalar(255));
  row.at<uint8_t>(0, 12) = 0;
  EXPECT_EQ(SlideColumn(row, 0, 20, 8), 21);
  // Column 29 blocked too: 21 fails (21 + 8), 19 passes (11, 27).
  row.at<uint8_t>(0, 29) = 0;
  EXPECT_EQ(SlideColumn(row, 0, 20, 8), 19);
  // Offset 20 on 40 columns: x - 20 >= 0 and x + 20 <= 39 never hold.
  EXPECT_FALSE(SlideColumn(row, 0, 20, 20).has_value());
}

// 40 x 30, open but for a post on columns 11..12 in rows 12..16 and a wall
// across row 19.
cv::Mat PostAndWall() {
  cv::Mat mask = OpenWithBlock(11, 12, 12, 16);
  mask.row(19).setTo(0);
  return mask;
}

TEST(AuthorsPath, SlidesAndSkipsRowsInSteps) {
  // HOG (20, 4), steps of 5, m = 4 per step (k-th node: x +- 4k):
  //   row  9, k 1: 20.5 - 0.5 * 5 / 25.5 = 20.402 -> 20; 16, 24 clear.
  //   row 14, k 2: 20.5 - 0.5 * 5 / 20.5 = 20.378 -> 20; 20 - 8 = 12 is
  //     the post; 21: 13 and 29 clear -> 21 (the slide).
  //   row 19, k 3: the wall, no column: skipped.
  //   row 24, k 4: from (21.5, 14.5): 21.5 - 1.5 * 10 / 15.5 = 20.532 ->
  //     20; 4, 36 clear.
  //   row 29, k 5: x +- 20 would need x >= 20 and x <= 19: skipped.
  const AuthorsPath path =
      PlanPath(PostAndWall(), {20, 4}, {5, 4, MarchUnit::kSteps});
  const std::vector<cv::Point> expected = {
      {20, 4}, {20, 9}, {21, 14}, {20, 24}};
  EXPECT_EQ(path.nodes, expected);
  EXPECT_EQ(path.guide(), cv::Point(20, 24));
}

TEST(AuthorsPath, RowsMarchedInPixelRows) {
  // m = 4 per pixel row: the first node (5 rows down) already needs
  // x +- 20, impossible on 40 columns, and so does every later one: the
  // HOG alone, and it guides.
  const cv::Mat mask = PostAndWall();
  const AuthorsPath path = PlanPath(mask, {20, 4}, {5, 4, MarchUnit::kRows});
  EXPECT_EQ(path.nodes, std::vector<cv::Point>{cv::Point(20, 4)});
  EXPECT_EQ(path.guide(), cv::Point(20, 4));
  // m = 1 per row: row 9 (+-5) and row 14 (+-10: 10 and 30, beside the
  // post) at column 20 (20.402 and 20.5 - 0.5 * 5 / 20.5 = 20.378); row 19
  // is the wall; rows 24 and 29 need +-20 and +-25: skipped.
  const AuthorsPath one = PlanPath(mask, {20, 4}, {5, 1, MarchUnit::kRows});
  const std::vector<cv::Point> expected = {{20, 4}, {20, 9}, {20, 14}};
  EXPECT_EQ(one.nodes, expected);
}

TEST(AuthorsServo, PdLoopFiltersItsDerivative) {
  // PD(0.4, 0.7), low-pass 0.8, dt 0.1, errors 5, 4.9, 4.85:
  //   1: d_raw 0, d_f 0: 0.4 * 5 = 2
  //   2: d_raw -1, d_f 0.2 * -1 = -0.2: 1.96 - 0.14 = 1.82
  //   3: d_raw -0.5, d_f 0.8 * -0.2 + 0.2 * -0.5 = -0.26: 1.94 - 0.182
  PdLoop pd(0.4, 0.7, 0.8);
  EXPECT_NEAR(pd.Step(5.0, 0.1), 2.0, 1e-12);
  EXPECT_NEAR(pd.Step(4.9, 0.1), 1.82, 1e-12);
  EXPECT_NEAR(pd.derivative(), -0.2, 1e-12);
  EXPECT_NEAR(pd.Step(4.85, 0.1), 1.758, 1e-12);
  EXPECT_NEAR(pd.derivative(), -0.26, 1e-12);
  // dt 0: no new difference, the filter decays: d_f = 0.8 * -0.26.
  EXPECT_NEAR(pd.Step(4.0, 0.0), 1.6 + 0.7 * -0.208, 1e-12);
  pd.Reset();
  EXPECT_NEAR(pd.Step(1.0, 0.1), 0.4, 1e-12) << "first tick after Reset";
  // The other two loops at their gains, two ticks each:
  //   prox PD(0.015, 0.0011), e 30 then 20: 0.45; d_raw -100, d_f -20:
  //     0.3 - 0.022 = 0.278
  //   phi PD(0.07, 0.02), phi 0.5 then 0.3: 0.035; d_raw -2, d_f -0.4:
  //     0.021 - 0.008 = 0.013
  PdLoop prox(0.015, 0.0011, 0.8);
  EXPECT_NEAR(prox.Step(30, 0.1), 0.45, 1e-12);
  EXPECT_NEAR(prox.Step(20, 0.1), 0.278, 1e-12);
  PdLoop phi(0.07, 0.02, 0.8);
  EXPECT_NEAR(phi.Step(0.5, 0.1), 0.035, 1e-12);
  EXPECT_NEAR(phi.Step(0.3, 0.1), 0.013, 1e-12);
}

TEST(AuthorsServo, LambdaIsTheShortestBottomRun) {
  // Runs standing on the bottom row, per column: 3 3 2 3 4 4 3 2 (column
  // 1's island at row 1 is above a gap and does not count): lambda 2.
  cv::Mat mask = MaskFromRows({
      "........",
      ".##.....",
      "....##..",
      "##.####.",
      "########",
      "########",
  });
  std::vector<int> psi;
  EXPECT_EQ(BottomRunProximity(mask, &psi), 2);
  mask.at<uint8_t>(5, 7) = 0;  // Column 7 closed at the bottom: 0.
  EXPECT_EQ(BottomRunProximity(mask, &psi), 0);
  EXPECT_EQ(BottomRunProximity(cv::Mat(6, 8, CV_8U, cv::Scalar(255)), &psi), 6);
}

TEST(AuthorsServo, SpeedLoopsAndTheBand) {
  AuthorsServo servo({});  // The code's defaults, 0.5 m/s, 3.14 rad/s.
  // lambda 100: e = 50 >= 20, v = v_goal = 0.4 * 1 = 0.4; omega 0.07 * 0.2.
  Action a = servo.Step(1.0, 100, 0.2, 0.1);
  EXPECT_NEAR(a.v, 0.4, 1e-12);
  EXPECT_NEAR(a.omega, 0.014, 1e-12);
  // Goal 0.9, lambda 60: e = 10 < 20, v = v_prox; its d_raw is
  // (10 - 50) / 0.1 = -400, d_f -80: 0.015 * 10 - 0.0011 * 80 = 0.062.
  a = servo.Step(0.9, 60, 0.2, 0.1);
  EXPECT_NEAR(a.v, 0.062, 1e-12);
  // Goal 0.9 again, lambda 70: e = 20, not < 20: v_goal, whose loop kept
  // stepping (d_raw -1 at tick 2, d_f -0.2; now d_raw 0, d_f -0.16):
  // 0.36 - 0.7 * 0.16 = 0.248.
  a = servo.Step(0.9, 70, 0.2, 0.1);
  EXPECT_NEAR(a.v, 0.248, 1e-12);
}

TEST(AuthorsServo, ReversesWhenTooCloseAndSaturates) {
  AuthorsServo servo({});
  // lambda 30: e = -20, v_prox = -0.3 (first tick): it backs up.
  EXPECT_NEAR(servo.Step(5.0, 30, 0.0, 0.1).v, -0.3, 1e-12);
  servo.Reset();
  // lambda 0: e = -50, -0.75 saturates at -0.5; goal 5 m: v_goal 2 -> 0.5.
  EXPECT_DOUBLE_EQ(servo.Step(5.0, 0, 0.0, 0.1).v, -0.5);
  servo.Reset();
  EXPECT_DOUBLE_EQ(servo.Step(5.0, 480, 0.0, 0.1).v, 0.5);
  // phi in degrees: 0.1 rad = 5.7296 deg, omega 0.40107; 1 rad: 4.01 ->
  // 3.14.
  AuthorsServoGains deg;
  deg.phi_unit = PhiUnit::kDeg;
  AuthorsServo in_degrees(deg);
  EXPECT_NEAR(in_degrees.Step(5.0, 480, 0.1, 0.1).omega, 0.07 * 0.1 * 180 / kPi,
              1e-12);
  in_degrees.Reset();
  EXPECT_DOUBLE_EQ(in_degrees.Step(5.0, 480, 1.0, 0.1).omega, 3.14);
  in_degrees.Reset();
  EXPECT_DOUBLE_EQ(in_degrees.Step(5.0, 480, -1.0, 0.1).omega, -3.14);
}

TEST(AuthorsServo, NoGuideNodeRestartsTheTurnLoop) {
  AuthorsServo servo({});
  servo.Step(5.0, 480, 0.5, 0.1);
  EXPECT_EQ(servo.Step(5.0, 480, std::nullopt, 0.1).omega, 0.0);
  // A first tick again: 0.07 * 0.3, no derivative from 0.5.
  EXPECT_NEAR(servo.Step(5.0, 480, 0.3, 0.1).omega, 0.021, 1e-12);
}

TEST(AuthorsConfig, TableNamesDefaultsAndRanges) {
  const std::vector<ParamSpec> specs = AuthorsConfig::Table().Specs();
  EXPECT_EQ(specs.size(), 19u);
  for (const ParamSpec& s : specs) {
    EXPECT_EQ(s.name.rfind("authors_", 0), 0u) << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
  }
  const AuthorsConfig c;
  EXPECT_EQ(c.authors_w2, 100.0);
  EXPECT_EQ(c.authors_march_unit, MarchUnit::kRows);
  EXPECT_EQ(c.authors_phi_unit, PhiUnit::kRad);
  const AuthorsConfig set = AuthorsConfig::Table().FromJson(
      {{"authors_march_unit", "steps"}, {"authors_phi_unit", "deg"}});
  EXPECT_EQ(set.authors_march_unit, MarchUnit::kSteps);
  EXPECT_EQ(set.authors_phi_unit, PhiUnit::kDeg);
  AuthorsConfig bad;
  bad.authors_step_px = 0;
  EXPECT_THROW(bad.Validate(), ParamError);
  EXPECT_THROW(AuthorsConfig::Table().FromJson({{"authors_lowpass", 1.5}}),
               ParamError);
}

// The planner on the paper's 640 x 480 camera.
PlannerContext Context(double v_max = 1.0, double omega_max = 1.5) {
  PlannerContext context{CameraModel{CameraSpec{}}, RobotSpec{}, 0.1};
  context.robot.v_max = v_max;
  context.robot.omega_max = omega_max;
  return context;
}

Observation Seeing(const cv::Mat& mask, const Vector2d& goal) {
  Observation o;
  o.mask = mask;
  o.goal_body = goal;
  return o;
}

TEST(AuthorsPlanner, StopsAtTheGoal) {
  AuthorsPovNavPlanner planner({}, Context());
  EXPECT_TRUE(planner.needs().mask);
  EXPECT_FALSE(planner.needs().depth);
  EXPECT_FALSE(planner.needs().labels);
  const cv::Mat open(480, 640, CV_8U, cv::Scalar(255));
  PlannerTrace trace;
  // |(0.3, 0.1)| = 0.32 and 0.5 itself are within 0.5 m.
  for (const Vector2d& goal : {Vector2d(0.3, 0.1), Vector2d(0.5, 0.0)}) {
    const Action a = planner.Act(Seeing(open, goal), &trace);
    EXPECT_EQ(a.v, 0.0);
    EXPECT_EQ(a.omega, 0.0);
    EXPECT_EQ(trace.notes["mode"], "at_goal");
  }
  // 0.6 m ahead on open ground: v_goal = 0.4 * 0.6 (lambda 480, e 430).
  EXPECT_NEAR(planner.Act(Seeing(open, {0.6, 0.0}), nullptr).v, 0.24, 1e-12);
}

TEST(AuthorsPlanner, BacksUpWhenTheGroundEndsClose) {
  // Only rows 450..479 navigable: lambda 30, e = -20, v = 0.015 * -20.
  // Goal ahead: POG row 0, so the HOG is on row 450 (the nearest row with
  // candidates), at u = 319 (ties with 320 at dx -+0.5, the left wins).
  // Rows 455..475 (marched 5..25, side checks +-20..+-100) all hold at
  // column 319 (x = 319.5 + 0.5 * 5 / (29.5 - 5j) stays below 320): the
  // guide is (319, 475), phi = atan2(320 - 319.5, 480 - 475.5).
  cv::Mat mask(480, 640, CV_8U, cv::Scalar(0));
  mask.rowRange(450, 480).setTo(255);
  AuthorsPovNavPlanner planner({}, Context());
  PlannerTrace trace;
  const Action a = planner.Act(Seeing(mask, {8.0, 0.0}), &trace);
  EXPECT_NEAR(a.v, -0.3, 1e-12);
  EXPECT_NEAR(a.omega, 0.07 * std::atan2(0.5, 4.5), 1e-12);
  EXPECT_EQ(trace.notes["mode"], "servo");
  EXPECT_EQ(trace.scalars["lambda_px"], 30.0);
  EXPECT_NEAR(trace.scalars["phi"], std::atan2(0.5, 4.5), 1e-12);
  ASSERT_EQ(trace.lines.size(), 1u);
  EXPECT_EQ(trace.lines[0].name, "path");
  EXPECT_EQ(trace.lines[0].points.size(), 6u);
  bool hog = false;
  for (const TracePoint& p : trace.points) {
    if (p.name == "hog") {
      hog = true;
      EXPECT_EQ(p.point, Vector2d(319.5, 450.5));
    }
    if (p.name == "guide") {
      EXPECT_EQ(p.point, Vector2d(319.5, 475.5));
    }
  }
  EXPECT_TRUE(hog);
  // Same frame again: e unchanged, no derivative: still -0.3.
  EXPECT_NEAR(planner.Act(Seeing(mask, {8.0, 0.0}), nullptr).v, -0.3, 1e-12);
}

TEST(AuthorsPlanner, NoHogTurnsNotAndBacksUp) {
  // Nothing navigable: no candidate, omega 0; lambda 0, e = -50, v_prox
  // -0.75 saturated at -0.5.
  AuthorsPovNavPlanner planner({}, Context());
  PlannerTrace trace;
  const Action a = planner.Act(
      Seeing(cv::Mat(480, 640, CV_8U, cv::Scalar(0)), {8.0, 0.0}), &trace);
  EXPECT_EQ(a.omega, 0.0);
  EXPECT_DOUBLE_EQ(a.v, -0.5);
  EXPECT_EQ(trace.notes["mode"], "no_hog");
}

TEST(AuthorsPlanner, KeepsToTheRobotsLimits) {
  // Goal 8 m to the left: POG at the bottom-left corner (0, 480), row 479,
  // angle -pi/2. Row 479's candidates are u in 10..629; u = 10 is nearest
  // (atan2(-309.5, 0.5)). No rows below: the HOG guides, phi =
  // atan2(309.5, 0.5) = 1.5692 rad = 89.91 deg. In degrees omega = 6.29,
  // beyond the robot's 1.0; v_goal = 0.4 * 8 = 3.2, beyond 0.3.
  AuthorsConfig config;
  config.authors_phi_unit = PhiUnit::kDeg;
  AuthorsPovNavPlanner planner(config, Context(0.3, 1.0));
  const cv::Mat open(480, 640, CV_8U, cv::Scalar(255));
  Action a = planner.Act(Seeing(open, {0.0, 8.0}), nullptr);
  EXPECT_DOUBLE_EQ(a.v, 0.3);
  EXPECT_DOUBLE_EQ(a.omega, 1.0);
  AuthorsPovNavPlanner right(config, Context(0.3, 1.0));
  a = right.Act(Seeing(open, {0.0, -8.0}), nullptr);
  EXPECT_DOUBLE_EQ(a.omega, -1.0);
  // In radians (the default) the same turn is 0.07 * 1.5692 = 0.110.
  AuthorsPovNavPlanner in_radians({}, Context(0.3, 1.0));
  a = in_radians.Act(Seeing(open, {0.0, 8.0}), nullptr);
  EXPECT_NEAR(a.omega, 0.07 * std::atan2(309.5, 0.5), 1e-12);
}

TEST(AuthorsPlanner, ActsOnEveryBearingWithoutFaults) {
  const PlannerContext context = Context();
  std::vector<cv::Mat> masks;
  masks.emplace_back(480, 640, CV_8U, cv::Scalar(255));  // Open ground.
  masks.emplace_back(480, 640, CV_8U, cv::Scalar(0));    // Blocked.
  cv::Mat block(480, 640, CV_8U, cv::Scalar(255));
  block(cv::Rect(250, 0, 140, 360)).setTo(0);  // A block ahead.
  block.rowRange(0, 160).setTo(0);             // Sky.
  masks.push_back(block);
  const double corner = std::atan(320.0 / 480.0);
  for (const char* unit : {"rows", "steps"}) {
    for (const char* phi : {"rad", "deg"}) {
      const AuthorsConfig config = AuthorsConfig::Table().FromJson(
          {{"authors_march_unit", unit}, {"authors_phi_unit", phi}});
      for (const cv::Mat& mask : masks) {
        AuthorsPovNavPlanner planner(config, context);
        for (double theta :
             {0.0, 10 * kPi / 180, -10 * kPi / 180, corner, -corner, kPi / 2,
              -kPi / 2, 3 * kPi / 4, -3 * kPi / 4, kPi, -kPi}) {
          const Vector2d goal(std::cos(theta), std::sin(theta));
          PlannerTrace trace;
          const Action a = planner.Act(Seeing(mask, 8.0 * goal), &trace);
          ASSERT_TRUE(std::isfinite(a.v) && std::isfinite(a.omega))
              << unit << " " << phi << " theta " << theta;
          EXPECT_LE(std::abs(a.v), 0.5 + 1e-12);
          EXPECT_LE(std::abs(a.omega), 1.5 + 1e-12);
        }
        const Action stop = planner.Act(Seeing(mask, {0.3, 0.1}), nullptr);
        EXPECT_EQ(stop.v, 0.0);
        EXPECT_EQ(stop.omega, 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace povbench::povnav::authors
