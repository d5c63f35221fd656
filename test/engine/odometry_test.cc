// Goal and odometry noise (the suite key "odometry", world/sensors/odometry.h).
//
// The model, from world/sensors/odometry.cc:
// - the goal carries a constant world-frame offset g = s * (n1, n2), n1, n2
//   standard normals drawn once, at construction (s = goal_offset_sigma);
// - each Update measures the true motion since the last one in the last
//   body frame (a step of length delta, a turn theta) and adds to the step
//   independent N(0, (d sqrt(delta))^2) noise per axis (d =
//   drift_per_metre), and to the turn N(0, (yr sqrt|theta| + ym
//   sqrt(delta))^2) (yr = yaw_drift_per_radian, ym = yaw_drift_per_metre);
// - the goal handed over is the believed pose's inverse of the goal.
// So along a straight line at constant yaw (no turn, no yaw noise), the
// position error is a sum of independent normals of variances d^2 delta_i:
// N(0, d^2 L) per axis after L metres, however L is cut into steps. The
// RMS error grows as d sqrt(L), E|e|^2 = 2 d^2 L in proportion to L.
// Likewise turning in place through Theta: yaw error N(0, yr^2 Theta).
#include "world/sensors/odometry.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/episode.h"
#include "test/test_support.h"
#include "world/geometry/geometry.h"

namespace povbench {
namespace {

using Eigen::Vector2d;

// Mean, standard deviation (about the sample mean) of a sample.
struct Moments {
  double mean = 0.0;
  double sd = 0.0;
};

Moments MomentsOf(const std::vector<double>& xs) {
  double sum = 0.0;
  for (double x : xs) {
    sum += x;
  }
  const double mean = sum / xs.size();
  double ss = 0.0;
  for (double x : xs) {
    ss += (x - mean) * (x - mean);
  }
  return {mean, std::sqrt(ss / (xs.size() - 1))};
}

// The mean square (the variance about a known mean of 0).
double MeanSquare(const std::vector<double>& xs) {
  double ss = 0.0;
  for (double x : xs) {
    ss += x * x;
  }
  return ss / xs.size();
}

// A trajectory of true poses: an arc with turns both ways.
std::vector<Pose2> Wiggle(const Pose2& start, int n) {
  std::vector<Pose2> out;
  Pose2 p = start;
  for (int i = 0; i < n; ++i) {
    const double omega = 0.8 * std::sin(0.02 * i);
    p.yaw = WrapAngle(p.yaw + omega * 0.01);
    p.x += 0.01 * std::cos(p.yaw);
    p.y += 0.01 * std::sin(p.yaw);
    out.push_back(p);
  }
  return out;
}

TEST(Odometry, ExactGivesTheTrueGoalInTheBodyFrameExactly) {
  const OdometrySpec exact;
  ASSERT_TRUE(exact.exact());
  const Pose2 start{1.3, -0.7, 0.4};
  const Vector2d goal(5.1, 2.9);
  Rng rng(17);
  Odometry odometry(exact, start, goal, &rng);
  EXPECT_EQ(odometry.GoalInBody(), start.Inverse(goal));
  for (const Pose2& truth : Wiggle(start, 700)) {
    odometry.Update(truth);
    // Bitwise: the same computation on the same pose.
    ASSERT_EQ(odometry.GoalInBody(), truth.Inverse(goal));
    ASSERT_EQ(odometry.believed().x, truth.x);
    ASSERT_EQ(odometry.believed().yaw, truth.yaw);
  }
  // Exact odometry draws nothing: the stream (shared with the
  // segmentation model in an episode) is untouched.
  Rng fresh(17);
  EXPECT_EQ(rng.NextU64(), fresh.NextU64());
}

// Turns while driving, whatever it sees.
class Arc : public Planner {
 public:
  PlannerNeeds needs() const override { return {}; }
  Action Act(const Observation&, PlannerTrace*) override { return {0.6, 0.3}; }
};

struct Ticks {
  std::vector<Pose2> poses;
  std::vector<Vector2d> goals;  // obs.goal_body, as the planner got it.
};

Ticks DriveArc(const OdometrySpec& spec, uint64_t seed, const Pose2& start,
               const Vector2d& goal) {
  const Scenario s = testing::ScenarioFromJson(testing::EmptyArena().dump());
  const TerrainMap terrain(s);
  EpisodeSetup setup;
  setup.scenario = &s;
  setup.terrain = &terrain;
  setup.pair.start = {start.x, start.y, start.yaw};
  setup.pair.goal = goal;
  setup.planner_name = "arc";
  setup.odometry = spec;
  setup.seed = seed;
  Arc planner;
  Ticks ticks;
  RunEpisode(setup, planner, [&](const TickView& view) {
    ticks.poses.push_back(view.pose);
    ticks.goals.push_back(view.observation->goal_body);
  });
  return ticks;
}

TEST(Odometry, ExactInAnEpisodeHandsThePlannerTheTrueGoal) {
  // A start whose yaw is no float (Box2D keeps poses as floats).
  const Pose2 start{5.0, 5.0, 0.3};
  const Vector2d goal(25.0, 20.0);
  const Ticks t = DriveArc(OdometrySpec{}, 3, start, goal);
  ASSERT_GT(t.goals.size(), 50u);
  // Tick 0: RunEpisode seeds the odometry with the requested start (in
  // doubles) while the world holds it rounded to floats, so the first goal
  // is in the requested frame, not quite the world's. The rounding: x, y =
  // 5 are floats; the yaw 0.3 rounds by at most half a float ulp (2^-26
  // rad), which turns the goal 25 m away by at most 25 * 2^-26 = 3.73e-7 m.
  EXPECT_LE((t.goals[0] - t.poses[0].Inverse(goal)).norm(),
            25.0 * std::ldexp(1.0, -26));
  EXPECT_EQ(t.goals[0], start.Inverse(goal));
  // From the first physics step on, the believed pose is the world's.
  for (size_t i = 1; i < t.goals.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(t.goals[i], t.poses[i].Inverse(goal));
  }
}

TEST(Odometry, GoalOffsetHasMeanZeroAndSigmaPerAxis) {
  // Over N seeds at the identity pose, the offset is GoalInBody - goal.
  // Bounds at 4 standard errors: the mean's is s / sqrt(N); a normal
  // sample's standard deviation's is about s / sqrt(2 (N - 1)); the
  // correlation's about 1 / sqrt(N).
  constexpr int kN = 20000;
  const double s = 0.25;
  OdometrySpec spec;
  spec.goal_offset_sigma = s;
  const Vector2d goal(6.0, -3.0);
  std::vector<double> ox, oy;
  double cross = 0.0;
  for (int seed = 1; seed <= kN; ++seed) {
    Rng rng(seed);
    Odometry odometry(spec, {0.0, 0.0, 0.0}, goal, &rng);
    const Vector2d offset = odometry.GoalInBody() - goal;
    ox.push_back(offset.x());
    oy.push_back(offset.y());
    cross += offset.x() * offset.y();
  }
  const Moments mx = MomentsOf(ox);
  const Moments my = MomentsOf(oy);
  const double mean_bound = 4.0 * s / std::sqrt(kN);
  const double sd_bound = 4.0 * s / std::sqrt(2.0 * (kN - 1));
  EXPECT_NEAR(mx.mean, 0.0, mean_bound);
  EXPECT_NEAR(my.mean, 0.0, mean_bound);
  EXPECT_NEAR(mx.sd, s, sd_bound);
  EXPECT_NEAR(my.sd, s, sd_bound);
  EXPECT_NEAR(cross / kN / (mx.sd * my.sd), 0.0, 4.0 / std::sqrt(kN));
}

TEST(Odometry, GoalOffsetIsConstantInTheWorldAndNotDrift) {
  // With only the offset, the motion is integrated without noise: the goal
  // believed in the world stays goal + g along any trajectory.
  OdometrySpec spec;
  spec.goal_offset_sigma = 0.5;
  const Pose2 start{2.0, 1.0, -0.6};
  const Vector2d goal(9.0, 4.0);
  Rng rng(5);
  Odometry odometry(spec, start, goal, &rng);
  // The offset is the first two draws of the stream.
  Rng same(5);
  const Vector2d g(0.5 * same.Normal(), 0.5 * same.Normal());
  ASSERT_GT(g.norm(), 1e-3);
  EXPECT_LT((start.Apply(odometry.GoalInBody()) - (goal + g)).norm(), 1e-12);
  for (const Pose2& truth : Wiggle(start, 700)) {
    odometry.Update(truth);
  }
  const Pose2 end = Wiggle(start, 700).back();
  EXPECT_LT((odometry.believed().xy() - end.xy()).norm(), 1e-9);
  EXPECT_LT((end.Apply(odometry.GoalInBody()) - (goal + g)).norm(), 1e-9);
}

TEST(Odometry, GoalOffsetInAnEpisodeIsTheFirstDrawOfItsStream) {
  // RunEpisode builds the odometry first from Rng(seed): the goal the
  // planner gets at every tick is goal + g in the robot's frame.
  OdometrySpec spec;
  spec.goal_offset_sigma = 0.4;
  const Pose2 start{5.0, 5.0, 0.0};
  const Vector2d goal(25.0, 20.0);
  Rng rng(11);
  const Vector2d g(0.4 * rng.Normal(), 0.4 * rng.Normal());
  const Ticks t = DriveArc(spec, 11, start, goal);
  ASSERT_GT(t.goals.size(), 50u);
  for (size_t i = 0; i < t.goals.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_LT((t.goals[i] - t.poses[i].Inverse(goal + g)).norm(), 1e-5);
  }
}

// The position errors (truth - believed, per axis, both axes pooled) after
// driving `length` m along +x at yaw 0 in steps of `step` m, over `n` seeds.
std::vector<double> StraightErrors(const OdometrySpec& spec, double length,
                                   double step, int n) {
  const Vector2d goal(100.0, 0.0);
  const int steps = static_cast<int>(std::lround(length / step));
  std::vector<double> out;
  for (int seed = 1; seed <= n; ++seed) {
    Rng rng(1000 + seed);
    Odometry odometry(spec, {0.0, 0.0, 0.0}, goal, &rng);
    Pose2 truth;
    for (int i = 1; i <= steps; ++i) {
      truth.x = i * step;
      odometry.Update(truth);
    }
    // The goal's error in the body frame: with yaw exact (0), the
    // believed goal minus the true one is truth - believed.
    EXPECT_EQ(odometry.believed().yaw, 0.0);
    const Vector2d e = odometry.GoalInBody() - truth.Inverse(goal);
    out.push_back(e.x());
    out.push_back(e.y());
  }
  return out;
}

TEST(Odometry, DriftGrowsAsARandomWalkInTheDistanceDriven) {
  // Per axis N(0, d^2 L) (see the top). The mean square of 2N pooled
  // samples estimates d^2 L with a relative standard error sqrt(2 / 2N);
  // the mean with d sqrt(L) / sqrt(2N).
  constexpr int kN = 3000;
  const double d = 0.05;
  OdometrySpec spec;
  spec.drift_per_metre = d;
  const double rel_bound = 4.0 * std::sqrt(1.0 / kN);
  double ms_at_1 = 0.0;
  for (double length : {1.0, 4.0, 9.0}) {
    SCOPED_TRACE(length);
    // 1 cm steps: the robot at 1 m/s and 100 Hz physics.
    const std::vector<double> e = StraightErrors(spec, length, 0.01, kN);
    const double ms = MeanSquare(e);
    EXPECT_NEAR(ms / (d * d * length), 1.0, rel_bound);
    EXPECT_NEAR(MomentsOf(e).mean, 0.0,
                4.0 * d * std::sqrt(length) / std::sqrt(2.0 * kN));
    if (length == 1.0) {
      ms_at_1 = ms;
    } else {
      // In proportion: E|e|^2 at L m is L times that at 1 m.
      EXPECT_NEAR(ms / ms_at_1, length, 2.0 * rel_bound * length);
    }
  }
}

TEST(Odometry, DriftDoesNotDependOnTheStepSize) {
  // The same 4 m in 8 steps of 0.5 m: still d^2 L per axis. (A model with
  // per-step sigma d * delta would give d^2 delta L: 50 times less at
  // 1 cm than at 0.5 m.)
  constexpr int kN = 3000;
  const double d = 0.05;
  OdometrySpec spec;
  spec.drift_per_metre = d;
  const double ms = MeanSquare(StraightErrors(spec, 4.0, 0.5, kN));
  EXPECT_NEAR(ms / (d * d * 4.0), 1.0, 4.0 * std::sqrt(1.0 / kN));
}

TEST(Odometry, YawDriftPerRadianGrowsWithTheAngleTurned) {
  // Turning in place through Theta = 3 rad in 0.015 rad steps (1.5 rad/s
  // at 100 Hz): no distance, so no position noise, and the yaw error is
  // N(0, yr^2 Theta).
  constexpr int kN = 3000;
  const double yr = 0.02;
  OdometrySpec spec;
  spec.yaw_drift_per_radian = yr;
  std::vector<double> errors;
  for (int seed = 1; seed <= kN; ++seed) {
    Rng rng(seed);
    Odometry odometry(spec, {1.0, 2.0, 0.0}, {5.0, 2.0}, &rng);
    Pose2 truth{1.0, 2.0, 0.0};
    for (int i = 1; i <= 200; ++i) {
      truth.yaw = WrapAngle(0.015 * i);
      odometry.Update(truth);
    }
    ASSERT_EQ(odometry.believed().xy(), truth.xy());
    errors.push_back(WrapAngle(odometry.believed().yaw - truth.yaw));
  }
  EXPECT_NEAR(MeanSquare(errors) / (yr * yr * 3.0), 1.0,
              4.0 * std::sqrt(2.0 / kN));
}

TEST(Odometry, YawDriftPerMetreGrowsWithTheDistance) {
  // Straight along x for L = 4 m in 1 cm steps: yaw error N(0, ym^2 L).
  constexpr int kN = 3000;
  const double ym = 0.01;
  OdometrySpec spec;
  spec.yaw_drift_per_metre = ym;
  std::vector<double> errors;
  for (int seed = 1; seed <= kN; ++seed) {
    Rng rng(seed);
    Odometry odometry(spec, {0.0, 0.0, 0.0}, {10.0, 0.0}, &rng);
    Pose2 truth;
    for (int i = 1; i <= 400; ++i) {
      truth.x = 0.01 * i;
      odometry.Update(truth);
    }
    errors.push_back(WrapAngle(odometry.believed().yaw - truth.yaw));
  }
  EXPECT_NEAR(MeanSquare(errors) / (ym * ym * 4.0), 1.0,
              4.0 * std::sqrt(2.0 / kN));
}

OdometrySpec AllNoise() {
  OdometrySpec spec;
  spec.goal_offset_sigma = 0.25;
  spec.drift_per_metre = 0.02;
  spec.yaw_drift_per_radian = 0.02;
  spec.yaw_drift_per_metre = 0.005;
  return spec;
}

TEST(Odometry, TheSameSeedReproducesTheSameNoise) {
  const Pose2 start{1.0, 1.0, 0.2};
  const Vector2d goal(8.0, 6.0);
  const std::vector<Pose2> path = Wiggle(start, 700);
  auto run = [&](uint64_t seed) {
    Rng rng(seed);
    Odometry odometry(AllNoise(), start, goal, &rng);
    std::vector<Vector2d> goals = {odometry.GoalInBody()};
    for (const Pose2& truth : path) {
      odometry.Update(truth);
      goals.push_back(odometry.GoalInBody());
    }
    return goals;
  };
  const std::vector<Vector2d> a = run(7);
  const std::vector<Vector2d> b = run(7);
  const std::vector<Vector2d> c = run(8);
  EXPECT_EQ(a, b);  // Bitwise, every step.
  EXPECT_NE(a.front(), c.front());
  EXPECT_NE(a.back(), c.back());
}

TEST(Odometry, TheSameSeedReproducesTheSameNoiseInAnEpisode) {
  const Pose2 start{5.0, 5.0, 0.3};
  const Vector2d goal(25.0, 20.0);
  const Ticks a = DriveArc(AllNoise(), 21, start, goal);
  const Ticks b = DriveArc(AllNoise(), 21, start, goal);
  const Ticks c = DriveArc(AllNoise(), 22, start, goal);
  ASSERT_GT(a.goals.size(), 50u);
  EXPECT_EQ(a.goals, b.goals);
  ASSERT_EQ(a.goals.size(), c.goals.size());  // Same (scripted) motion.
  EXPECT_NE(a.goals, c.goals);
  // And the noise is there: the goal differs from the true one.
  EXPECT_GT((a.goals.back() - a.poses.back().Inverse(goal)).norm(), 1e-3);
}

}  // namespace
}  // namespace povbench
