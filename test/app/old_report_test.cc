// Reports written before the metric table (report/metrics.h) existed stay
// readable: table, gate, merge and render read them. The data is the CI
// baseline as committed before that change (made at commit 55d324f).
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

const std::string kOld =
    testing::SourcePath("test/report/data/old_report_before_metric_table.json");

nlohmann::json OldDocument() {
  std::ifstream in(kOld);
  return nlohmann::json::parse(in);
}

TEST(OldReport, ReadsWithTheSummaryItWasWrittenWith) {
  const nlohmann::json doc = OldDocument();
  const Report report = ReadReport(kOld);
  ASSERT_EQ(report.episodes.size(), doc["episodes"].size());
  ASSERT_EQ(report.summary.size(), doc["summary"].size());
  for (size_t i = 0; i < report.summary.size(); ++i) {
    const nlohmann::json& was = doc["summary"][i];
    const SummaryRow& now = report.summary[i];
    EXPECT_EQ(now.planner, was["planner"]);
    EXPECT_EQ(now.successes, was["successes"]);
    for (const char* key : {"spl", "path_length_common_m", "time_to_goal_s",
                            "collisions", "min_clearance_m"}) {
      EXPECT_DOUBLE_EQ(now.Metric(key), was[key].get<double>())
          << now.scenario << " " << now.planner << " " << key;
    }
    // Metrics it never measured stay absent rather than read as zero.
    EXPECT_FALSE(now.HasMetric("near_miss_s"));
  }
}

TEST(OldReport, TablesWithoutTheColumnsItLacks) {
  const auto r = testing::RunPovbench("table " + kOld);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("| env2 | povnav | 4 | 1.00 [0.51, 1.00] |"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("Near-miss")));
}

TEST(OldReport, GatesAndMerges) {
  const auto gate = testing::RunPovbench(
      "gate --baseline " + kOld + " " + kOld + " --rules " +
      testing::SourcePath("reports/gate-rules.json"));
  ASSERT_EQ(gate.status, 0) << gate.err << gate.out;
  EXPECT_THAT(gate.out, HasSubstr("gate passed: 0 of"));
  const std::string dir = testing::TempDir("old_report");
  const auto merge =
      testing::RunPovbench("merge --out " + dir + "/m.json " + kOld);
  ASSERT_EQ(merge.status, 0) << merge.err;
  const Report merged = ReadReport(dir + "/m.json");
  EXPECT_EQ(merged.episodes.size(), ReadReport(kOld).episodes.size());
}

TEST(OldReport, RendersAnEpisodeFromItsSuiteEcho) {
  const std::string dir = testing::TempDir("old_report_render");
  const auto r = testing::RunPovbench(
      "render map " + kOld + " --episode env2:0 --out " + dir + "/map.png");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream png(dir + "/map.png", std::ios::binary);
  EXPECT_TRUE(png.good());
}

}  // namespace
}  // namespace povbench
