// The paper's reading of POVNav's sub-goal and path, and the other fair
// readings, on hand-made horizons with hand-computed answers
// (planners/povnav/README.md argues each reading).
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "planners/povnav/free_space.h"
#include "planners/povnav/hog.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/pareto.h"
#include "planners/povnav/planning_frame.h"
#include "planners/povnav/pog.h"
#include "planners/povnav/povnav_planner.h"

namespace povbench::povnav {
namespace {

using Eigen::Vector2d;

// A 20 x 12 image whose horizon slopes up to the left: psi(u) = 2 + u / 2
// (integer division), the image of a bare oblique wall. Row v of I^N is
// the run [0, 2v - 3]. With a constant half width of 2 px (body and
// obstacle alike) the free columns of row v are [2, 2v - 5] (row 11 runs
// to the right border, 19, so it keeps only the body: [2, 17]); rows 3 and
// above have none. So no horizon pixel is free at its own row: pixel u sits
// at row 2 + u/2, whose free columns end at 2(2 + u/2) - 5 <= u - 1.
// From p^s's column 10 with max_shift 3 the reachable columns are
//   row 11: {10}   row 10: [7, 13]   row 9: [4, 13]   row 8: [2, 11]
//   row 7: [2, 9]  row 6: [2, 7]     row 5: [2, 5]    row 4: [2, 3].
constexpr int kWidth = 20;
constexpr int kHeight = 12;

std::vector<int> ObliqueWall() {
  std::vector<int> psi(kWidth);
  for (int u = 0; u < kWidth; ++u) {
    psi[u] = 2 + u / 2;
  }
  return psi;
}

FreeSpace ObliqueFreeSpace() {
  const RowClearance clearance{std::vector<int>(kHeight, 2),
                               std::vector<int>(kHeight, 2)};
  FreeSpace free;
  free.Compute(ObliqueWall(), kHeight, clearance, 10.0, 3);
  return free;
}

TEST(Readings, ObliqueWallReachesAsComputedByHand) {
  const FreeSpace free = ObliqueFreeSpace();
  ASSERT_FALSE(free.blocked());
  EXPECT_EQ(free.start_column(), 10);
  const std::vector<std::pair<int, int>> reach = {
      {2, 3}, {2, 5}, {2, 7}, {2, 9}, {2, 11}, {4, 13}, {7, 13}, {10, 10}};
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const bool want =
          v >= 4 && u >= reach[v - 4].first && u <= reach[v - 4].second;
      ASSERT_EQ(free.Reachable(v, u), want) << u << "," << v;
    }
  }
  // No horizon pixel is reachable at its own row.
  const std::vector<int> psi = ObliqueWall();
  for (int u = 0; u < kWidth; ++u) {
    EXPECT_FALSE(free.Reachable(psi[u], u)) << u;
  }
}

TEST(Readings, NearestReachablePixelByHand) {
  const FreeSpace free = ObliqueFreeSpace();
  // From (9, 6): row 7's (9, 7) at distance 1; row 6's nearest is (7, 6)
  // at 2, row 8's (9, 8) at 2.
  auto at = free.NearestReachable(9, 6);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->u, 9);
  EXPECT_EQ(at->v, 7);
  // From (5, 2), above every reachable row: (3, 4) at sqrt(8) beats
  // (5, 5) at 3.
  at = free.NearestReachable(5, 2);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->u, 3);
  EXPECT_EQ(at->v, 4);
  // From (12, 8): (11, 8) and (12, 9) both at distance 1; the tie goes to
  // the higher row.
  at = free.NearestReachable(12, 8);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->u, 11);
  EXPECT_EQ(at->v, 8);
  // A reachable pixel is its own nearest.
  at = free.NearestReachable(3, 7);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->u, 3);
  EXPECT_EQ(at->v, 7);
}

TEST(Readings, HogOfTheObliqueWallIsUnreachableAndThePathEndsBelowIt) {
  // The goal straight ahead: the POG is the top border's centre, (12, 0)
  // in the planning frame; the diagonal is hypot(20, 12) = 23.32. Horizon
  // pixel u is at p = (9.5 - u/2, 9.5 - u). By hand, w1 = w2 = 1:
  //   u = 9:  p = (5.5, 0.5),  f1 = 0.0907, |pog - p| = 6.519, cost 0.3084
  //   u = 10: p = (4.5, -0.5), f1 = 0.1107, |pog - p| = 7.517, cost 0.3576
  //   u = 8:  p = (5.5, 1.5),  f1 = 0.2663, |pog - p| = 6.671, cost 0.3708
  //   u = 0:  p = (9.5, 9.5),  f1 = 0.7854, |pog - p| = 9.823, cost 0.6712
  // u = 9 has the least f1 of all, so it is Pareto-optimal, and the least
  // cost: the HOG is (9, 6). Row 6 reaches only [2, 7], so the path ends at
  // the reachable pixel nearest (9, 6): (9, 7).
  const PlanningFrame frame = PlanningFrame::BottomCentre(kWidth, kHeight);
  const Pog pog = PeripheralOpticGoal(0.0, frame);
  ASSERT_NEAR(pog.point.x(), 12.0, 1e-12);
  ASSERT_NEAR(pog.point.y(), 0.0, 1e-12);
  const std::vector<HorizonPixel> pixels =
      HorizonPixels(ObliqueWall(), frame, pog.angle);
  std::vector<Objectives> objectives;
  for (const HorizonPixel& px : pixels) {
    objectives.push_back({px.f1, px.f2});
  }
  const std::vector<size_t> pareto = ParetoOptimal(objectives);
  const auto hog =
      SelectHog(pixels, pareto, pog.point, frame.Diagonal(), HogWeights{});
  ASSERT_TRUE(hog.has_value());
  EXPECT_EQ(pixels[*hog].u, 9);
  EXPECT_EQ(pixels[*hog].v, 6);
  EXPECT_NEAR(HogCost(pixels[*hog].p, pixels[*hog].f1, pog.point,
                      frame.Diagonal(), HogWeights{}),
              0.0907 / std::numbers::pi + 6.519 / 23.32, 1e-3);
  const FreeSpace free = ObliqueFreeSpace();
  EXPECT_FALSE(free.Reachable(6, 9));
  const auto end = free.NearestReachable(9, 6);
  ASSERT_TRUE(end.has_value());
  EXPECT_EQ(end->u, 9);
  EXPECT_EQ(end->v, 7);
}

TEST(Readings, NothingReachableWhenTheStartIsBlocked) {
  std::vector<int> psi = ObliqueWall();
  for (int u = 8; u <= 12; ++u) {
    psi[u] = kHeight;  // An obstacle at the bottom, under p^s.
  }
  const RowClearance clearance{std::vector<int>(kHeight, 2),
                               std::vector<int>(kHeight, 2)};
  FreeSpace free;
  free.Compute(psi, kHeight, clearance, 10.0, 3);
  EXPECT_TRUE(free.blocked());
  EXPECT_FALSE(free.NearestReachable(5, 5).has_value());
}

// Brute force: eq. 5 over every pixel of I^N, row-major, strict.
std::optional<HorizonPixel> BruteBestPixel(
    const std::vector<int>& psi, const PlanningFrame& frame, double goal,
    const Vector2d& pog, const HogWeights& w,
    const std::optional<Vector2d>& prev) {
  std::optional<HorizonPixel> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (v < psi[u]) {
        continue;
      }
      const Vector2d p = frame.FromPixel(u, v);
      const double f1 = Deviation(p, goal);
      const double cost = HogCost(p, f1, pog, frame.Diagonal(), w, prev);
      if (cost < best_cost) {
        best_cost = cost;
        best = HorizonPixel{u, v, p, f1, p.norm()};
      }
    }
  }
  return best;
}

TEST(Readings, BestPixelOfImageIsTheBruteForceArgmin) {
  std::mt19937_64 rng(2026);
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 8 + static_cast<int>(rng() % 60);
    const int h = 6 + static_cast<int>(rng() % 40);
    const PlanningFrame frame = PlanningFrame::BottomCentre(w, h);
    std::vector<int> psi(w);
    for (int& p : psi) {
      p = static_cast<int>(rng() % (h + 1));  // h: a blocked column.
    }
    const double theta =
        (static_cast<double>(rng() % 10001) / 5000.0 - 1.0) * std::numbers::pi;
    const Pog pog = PeripheralOpticGoal(theta, frame);
    const HogWeights weights{0.5 + static_cast<double>(rng() % 4),
                             0.5 + static_cast<double>(rng() % 4),
                             trial % 3 == 0 ? 1.0 : 0.0};
    const std::optional<Vector2d> previous =
        trial % 3 == 0 ? std::optional<Vector2d>(Vector2d(h / 2.0, 1.0))
                       : std::nullopt;
    const auto want =
        BruteBestPixel(psi, frame, pog.angle, pog.point, weights, previous);
    const auto got =
        BestPixelOfImage(psi, frame, pog.angle, pog.point, weights, previous,
                         [](const Vector2d&) { return true; });
    ASSERT_EQ(want.has_value(), got.has_value()) << trial;
    if (want) {
      EXPECT_EQ(got->u, want->u) << trial;
      EXPECT_EQ(got->v, want->v) << trial;
    }
  }
}

// The whole planner on a 640 x 480 mask of an oblique wall: ground up to
// psi(u) = 200 + u / 4, sky above; the footprint's half width is over 40
// px at row 200 and wider below, so no 4 px step of the horizon holds it
// (near the vanishing row 159 it would). Under the rule of before
// (reachable_member) no Pareto member is reachable at its own row, so the
// robot says "blocked"; the paper's reading (full) keeps eq. 5's HOG and
// ends its path at the reachable pixel nearest it, found here by brute
// force over FreeSpace::Reachable.
TEST(Readings, PlannerOnAnObliqueWall) {
  const CameraModel camera{CameraSpec{}};
  const PlannerContext context{camera, RobotSpec{}, 0.1};
  cv::Mat mask(480, 640, CV_8U, cv::Scalar(0));
  std::vector<int> psi(640);
  for (int u = 0; u < 640; ++u) {
    psi[u] = 200 + u / 4;
    mask(cv::Rect(u, psi[u], 1, 480 - psi[u])).setTo(255);
  }
  Observation o;
  o.camera = &camera;
  o.mask = mask;
  o.goal_body = {8.0, -1.0};
  auto act = [&](const char* variant, PlannerTrace* trace) {
    PovNavPlanner planner(
        PovNavConfig::Table().FromJson({{"variant", variant}}), context);
    return planner.Act(o, trace);
  };
  PlannerTrace before;
  const Action blocked = act("reachable_member", &before);
  EXPECT_EQ(before.notes["mode"], "blocked");
  EXPECT_EQ(blocked.v, 0.0);
  PlannerTrace paper;
  const Action servo = act("full", &paper);
  EXPECT_EQ(paper.notes["mode"], "servo");
  EXPECT_GT(servo.v, 0.0);
  std::optional<Vector2d> hog, end;
  for (const TracePoint& p : paper.points) {
    if (p.name == "hog")
      hog = p.point;
    if (p.name == "path_end")
      end = p.point;
  }
  ASSERT_TRUE(hog && end);
  const int hu = static_cast<int>(hog->x());
  const int hv = static_cast<int>(hog->y());
  EXPECT_EQ(hv, psi[hu]) << "the HOG is a horizon pixel";
  // The nearest reachable pixel, by brute force over every pixel.
  const PovNavConfig config;
  FreeSpace free;
  free.Compute(psi, 480,
               FootprintClearance(camera, RobotSpec{}.footprint.y(),
                                  config.footprint_margin),
               320.0, config.max_shift);
  long long best = -1;
  int bu = -1, bv = -1;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (!free.Reachable(v, u))
        continue;
      const long long d2 =
          1LL * (u - hu) * (u - hu) + 1LL * (v - hv) * (v - hv);
      if (best < 0 || d2 < best) {
        best = d2;
        bu = u;
        bv = v;
      }
    }
  }
  ASSERT_GE(best, 1) << "the HOG itself is not reachable";
  EXPECT_EQ(static_cast<int>(end->x()), bu);
  EXPECT_EQ(static_cast<int>(end->y()), bv);
}

TEST(Readings, PlannerIsBlockedOnlyWhenNothingIsReachable) {
  const CameraModel camera{CameraSpec{}};
  const PlannerContext context{camera, RobotSpec{}, 0.1};
  // Ground everywhere but a post across the bottom centre.
  cv::Mat mask(480, 640, CV_8U, cv::Scalar(255));
  mask.rowRange(0, 150).setTo(0);
  mask(cv::Rect(280, 150, 80, 330)).setTo(0);
  Observation o;
  o.camera = &camera;
  o.mask = mask;
  o.goal_body = {8.0, 0.5};
  PovNavPlanner planner(PovNavConfig{}, context);
  PlannerTrace trace;
  const Action a = planner.Act(o, &trace);
  EXPECT_EQ(trace.notes["mode"], "blocked");
  EXPECT_EQ(a.v, 0.0);
  EXPECT_NE(a.omega, 0.0);
}

TEST(Readings, ThresholdsOutOfViewAreRefused) {
  const CameraModel camera{CameraSpec{}};
  const PlannerContext context{camera, RobotSpec{}, 0.1};
  // The paper's camera (0.5 m up, 10 degrees down, 69.4 x 54.9 degrees)
  // sees the ground from 0.2 + 0.5 / tan(10 + 27.44 degrees) = 0.853 m
  // ahead: 0.6 m is in its blind zone.
  for (const char* name :
       {"lambda_stop", "lambda0", "lookahead", "min_subgoal"}) {
    try {
      PovNavPlanner planner(PovNavConfig::Table().FromJson({{name, 0.6}}),
                            context);
      ADD_FAILURE() << name << " = 0.6 m was accepted";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.name(), name);
      EXPECT_NE(e.problem().find("0.853 m"), std::string::npos) << e.what();
    }
  }
  // 0.9 m is in view; lambda_stop must stay nearer than lambda0.
  EXPECT_NO_THROW(PovNavPlanner(
      PovNavConfig::Table().FromJson({{"lambda_stop", 0.9}}), context));
  EXPECT_THROW(PovNavPlanner(PovNavConfig::Table().FromJson(
                                 {{"lambda_stop", 3.0}, {"lambda0", 2.5}}),
                             context),
               ParamError);
}

}  // namespace
}  // namespace povbench::povnav
