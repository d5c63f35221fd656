// BARN's result lines and report_test.py's summary from hand-made trials.
#include "report/barn_export.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace povbench {
namespace {

EpisodeResult Trial(const std::string& scenario, Outcome outcome, double time,
                    double score) {
  EpisodeResult e;
  e.scenario = scenario;
  e.planner = "nav-stack";
  e.outcome = outcome;
  e.time_s = time;
  e.barn_score = score;
  return e;
}

TEST(BarnExport, LinesAsRunPyWritesThem) {
  Report report;
  report.episodes = {Trial("barn_0", Outcome::kSuccess, 30.0, 0.2),
                     Trial("barn_0", Outcome::kCollision, 12.5, 0.0),
                     Trial("barn_6", Outcome::kStuck, 100.0, 0.0)};
  const std::vector<BarnLine> lines = BarnLines(report, "nav-stack", "r.json");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(FormatBarnLine(lines[0]), "0 1 0 0 30.0000 0.2000");
  EXPECT_EQ(FormatBarnLine(lines[1]), "0 0 1 0 12.5000 0.0000");
  EXPECT_EQ(FormatBarnLine(lines[2]), "6 0 0 1 100.0000 0.0000");
}

TEST(BarnExport, SummaryAveragesPerWorldThenOverWorlds) {
  // World 0: 3 of 4 succeed in 20, 30, 40 s (score 0.3 each), 1 collides.
  // World 6: 1 of 2 succeeds in 50 s (0.1), 1 times out.
  std::vector<BarnLine> lines = {
      {0, true, false, false, 20.0, 0.3}, {0, true, false, false, 30.0, 0.3},
      {0, true, false, false, 40.0, 0.3}, {0, false, true, false, 5.0, 0.0},
      {6, true, false, false, 50.0, 0.1}, {6, false, false, true, 100.0, 0.0}};
  const BarnSummary s = SummarizeBarn(lines);
  EXPECT_EQ(s.worlds, 2);
  EXPECT_DOUBLE_EQ(s.success, (0.75 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(s.collision, (0.25 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(s.timeout, (0.0 + 0.5) / 2);
  EXPECT_DOUBLE_EQ(s.time_s, (30.0 + 50.0) / 2);  // Successes only.
  EXPECT_DOUBLE_EQ(s.metric, (0.9 / 4 + 0.1 / 2) / 2);
  EXPECT_EQ(FormatBarnSummary(s),
            "Avg Time: 40.0000, Avg Metric: 0.1375, Avg Success: 0.6250, Avg "
            "Collision: 0.1250, Avg Timeout: 0.2500");
}

TEST(BarnExport, NonBarnScenariosAreRefused) {
  Report report;
  report.episodes = {Trial("env3", Outcome::kSuccess, 30.0, 0.2)};
  EXPECT_THROW(BarnLines(report, "nav-stack", "r.json"), InputError);
  report.episodes = {Trial("barn_3", Outcome::kSuccess, 30.0, 0.2)};
  EXPECT_THROW(BarnLines(report, "dwa-full", "r.json"), InputError);
}

}  // namespace
}  // namespace povbench
