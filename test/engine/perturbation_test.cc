// The perturbations of a trial, against their specified distributions.
#include "engine/perturbation.h"

#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

namespace povbench {
namespace {

TEST(Perturbation, InactiveChangesNothing) {
  TrialPerturbation p(PerturbationSpec{.v_sigma = 0.1, .latency_jitter = 0.5},
                      false, 1);
  const Pose2 start{1.0, 2.0, 0.3};
  const Pose2 out = p.Start(start);
  EXPECT_EQ(out.x, 1.0);
  EXPECT_EQ(out.y, 2.0);
  EXPECT_EQ(out.yaw, 0.3);
  const Action a = p.Actuate({0.4, 0.2}, RobotSpec{});
  EXPECT_EQ(a.v, 0.4);
  EXPECT_EQ(a.omega, 0.2);
  EXPECT_EQ(p.DelaySteps(0.01), 0);
}

// Over many trials the start offsets have the default sigmas (2 cm, 1 deg)
// within four standard errors of a sample sd (sigma / sqrt(2 n)).
TEST(Perturbation, StartOffsetsHaveTheDefaultSigmas) {
  constexpr int kTrials = 4000;
  double sxx = 0.0, syy = 0.0, saa = 0.0;
  for (int k = 0; k < kTrials; ++k) {
    TrialPerturbation p(PerturbationSpec{}, true, 1000 + k);
    const Pose2 s = p.Start({5.0, 6.0, 1.0});
    sxx += (s.x - 5.0) * (s.x - 5.0);
    syy += (s.y - 6.0) * (s.y - 6.0);
    saa += (s.yaw - 1.0) * (s.yaw - 1.0);
  }
  const double tolerance = 4.0 / std::sqrt(2.0 * kTrials);  // Relative.
  EXPECT_NEAR(std::sqrt(sxx / kTrials) / 0.02, 1.0, tolerance);
  EXPECT_NEAR(std::sqrt(syy / kTrials) / 0.02, 1.0, tolerance);
  EXPECT_NEAR(std::sqrt(saa / kTrials) / (std::numbers::pi / 180.0), 1.0,
              tolerance);
}

TEST(Perturbation, ActuationStaysWithinTheLimitsAndLatencyWithinItsBound) {
  PerturbationSpec spec;
  spec.v_sigma = 0.5;
  spec.omega_sigma = 0.5;
  spec.latency_jitter = 0.05;
  TrialPerturbation p(spec, true, 3);
  RobotSpec robot;
  bool changed = false;
  std::set<int> delays;
  for (int k = 0; k < 2000; ++k) {
    const Action a = p.Actuate({robot.v_max, 0.0}, robot);
    EXPECT_LE(std::abs(a.v), robot.v_max);
    EXPECT_LE(std::abs(a.omega), robot.omega_max);
    changed = changed || a.omega != 0.0;
    delays.insert(p.DelaySteps(0.01));
  }
  EXPECT_TRUE(changed);
  // Uniform over 0..5 steps of 10 ms: every value drawn, none beyond.
  EXPECT_EQ(delays, (std::set<int>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace povbench
