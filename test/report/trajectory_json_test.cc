// The compact trajectory encoding (docs/formats.md, trajectory_d2)
// against integers worked out by hand, and the older form still read.
#include "report/trajectory_json.h"

#include <fstream>

#include <gtest/gtest.h>

#include "report/episode_result.h"
#include "report/report.h"

namespace povbench {
namespace {

TEST(TrajectoryJson, SamplesBecomeSecondDifferencesOfThousandths) {
  const std::vector<TrajectorySample> samples = {
      {0.0, 20.2457, 7.7169, 0.94394, 0.0, 0.0},
      {0.1, 20.2957, 7.7169, 0.94394, 0.5, 0.0},
      {0.2, 20.3457, 7.7179, 0.95394, 0.5, 0.1}};
  // In thousandths: t 0, 100, 200; x 20246, 20296, 20346; y 7717, 7717,
  // 7718; yaw 944, 944, 954; v 0, 500, 500; omega 0, 0, 100. With zeros
  // before the first sample, u_k - 2 u_(k-1) + u_(k-2):
  //   k = 0: u_0;  k = 1: u_1 - 2 u_0;  k = 2: u_2 - 2 u_1 + u_0.
  const nlohmann::json expected = {0,   20246,  7717,  944,  0,    0,  //
                                   100, -20196, -7717, -944, 500,  0,  //
                                   0,   0,      1,     10,   -500, 100};
  EXPECT_EQ(TrajectoryD2Json(samples), expected);
}

TEST(TrajectoryJson, SecondDifferencesSumBackToTheRoundedSamples) {
  // Summed twice: first differences 1000, 100 (t); -5, 5 (x); 3000, -3001
  // (y); -3142, 3149 (yaw); 250, -300 (v); 0, 15 (omega).
  const nlohmann::json d2 = {1000, -5, 3000,  -3142, 250,  0,
                             -900, 10, -6001, 6291,  -550, 15};
  const std::vector<TrajectorySample> out = TrajectoryFromD2(d2);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].t, 1.0);
  EXPECT_EQ(out[0].x, -0.005);
  EXPECT_EQ(out[0].y, 3.0);
  EXPECT_EQ(out[0].yaw, -3.142);
  EXPECT_EQ(out[0].v, 0.25);
  EXPECT_EQ(out[0].omega, 0.0);
  EXPECT_EQ(out[1].t, 1.1);
  EXPECT_EQ(out[1].x, 0.0);
  EXPECT_EQ(out[1].y, -0.001);
  EXPECT_EQ(out[1].yaw, 0.007);
  EXPECT_EQ(out[1].v, -0.05);
  EXPECT_EQ(out[1].omega, 0.015);
}

TEST(TrajectoryJson, RewritingARoundedTrajectoryChangesNothing) {
  // A long drive: the integers sum exactly, so no error accumulates and a
  // report read and written again (merge, resume) keeps every sample.
  std::vector<TrajectorySample> samples;
  for (int k = 0; k < 5000; ++k) {
    samples.push_back(
        {0.1 * k, 0.0123 * k, -0.0071 * k, 0.001 * (k % 6283), 0.5, 0.3});
  }
  const nlohmann::json once = TrajectoryD2Json(samples);
  const std::vector<TrajectorySample> back = TrajectoryFromD2(once);
  EXPECT_EQ(TrajectoryD2Json(back), once);
  EXPECT_NEAR(back.back().x, 0.0123 * 4999, 0.0005);
  EXPECT_NEAR(back.back().y, -0.0071 * 4999, 0.0005);
}

TEST(TrajectoryJson, MalformedDeltasAreRefused) {
  EXPECT_THROW(TrajectoryFromD2(nlohmann::json{1, 2, 3}),
               std::invalid_argument);
  EXPECT_THROW(TrajectoryFromD2(nlohmann::json{1, 2, 3, 4, 5, 0.5}),
               std::invalid_argument);
  EXPECT_THROW(TrajectoryFromD2(nlohmann::json::object()),
               std::invalid_argument);
}

nlohmann::json MinimalEpisode() {
  return {{"scenario", "env1"},
          {"pair", 0},
          {"planner", "povnav"},
          {"outcome", "success"}};
}

TEST(TrajectoryJson, AnEpisodeWritesEitherFormAndReadsBoth) {
  nlohmann::json old = MinimalEpisode();
  old["trajectory"] = {{0.0, 1.5, 2.25, 0.1, 0.0, 0.0},
                       {0.1, 1.55, 2.25, 0.1, 0.5, 0.0}};
  const EpisodeResult read = EpisodeResultFromJson(old);
  ASSERT_EQ(read.trajectory.size(), 2u);
  EXPECT_EQ(read.trajectory[1].x, 1.55);
  // By default the samples, as every run writes them.
  const nlohmann::json plain = ToJson(read);
  EXPECT_FALSE(plain.contains("trajectory_d2"));
  EXPECT_EQ(plain["trajectory"], old["trajectory"]);
  const nlohmann::json written =
      ToJson(read, TrajectoryForm::kSecondDifferences);
  EXPECT_FALSE(written.contains("trajectory"));
  // Thousandths 0, 1500, 2250, 100, 0, 0 then 100, 1550, 2250, 100, 500,
  // 0: the second row is u_1 - 2 u_0.
  EXPECT_EQ(written["trajectory_d2"],
            (nlohmann::json{0, 1500, 2250, 100, 0, 0,  //
                            100, -1450, -2250, -100, 500, 0}));
  const EpisodeResult again = EpisodeResultFromJson(written);
  EXPECT_EQ(again.trajectory[1].v, 0.5);
  EXPECT_TRUE(again.extra.empty());  // A known key, not kept as unknown.
}

}  // namespace
}  // namespace povbench
