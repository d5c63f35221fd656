// Tables from a hand-made report against golden files, and the numbers in
// them checked by hand.
#include "report/table.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "report/report.h"
#include "test/test_support.h"

namespace povbench {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kData = testing::SourcePath("test/report/data/");

TEST(Table, HandMadeReportMatchesTheGoldenFiles) {
  const Report report = ReadReport(kData + "hand_report.json");
  for (const auto& [format, golden] :
       {std::pair{TableFormat::kMarkdown, "hand_report.golden.md"},
        std::pair{TableFormat::kCsv, "hand_report.golden.csv"},
        std::pair{TableFormat::kLatex, "hand_report.golden.tex"}}) {
    // Wall time: the hand-made report has no CPU histograms.
    EXPECT_EQ(
        FormatTables(report, format, TableLayout::kLong, ComputeColumns::kWall),
        Read(kData + golden))
        << golden;
  }
}

TEST(Table, TheComputeColumnSaysItsClockAndBothCanBeShown) {
  const Report report = ReadReport(kData + "hand_report.json");
  // CPU time by default; this report is of before CPU histograms, so its
  // CPU column says "-", not 0.
  const std::string cpu_default = FormatTables(report, TableFormat::kCsv);
  EXPECT_NE(cpu_default.find("Compute CPU p50/p95 ms"), std::string::npos);
  EXPECT_EQ(cpu_default.find("Compute wall"), std::string::npos);
  EXPECT_NE(cpu_default.find(",1,-,3,1,"), std::string::npos) << cpu_default;
  const std::string wall = FormatTables(
      report, TableFormat::kCsv, TableLayout::kLong, ComputeColumns::kWall);
  EXPECT_NE(wall.find("Compute wall p50/p95 ms"), std::string::npos);
  EXPECT_EQ(wall.find("Compute CPU"), std::string::npos);
  const std::string both = FormatTables(
      report, TableFormat::kCsv, TableLayout::kLong, ComputeColumns::kBoth);
  EXPECT_NE(both.find("Compute wall p50/p95 ms,Compute CPU p50/p95 ms"),
            std::string::npos);
  const std::string cpu = FormatTables(
      report, TableFormat::kCsv, TableLayout::kLong, ComputeColumns::kCpu);
  EXPECT_EQ(cpu.find("Compute wall"), std::string::npos);
}

TEST(Table, EveryOutcomeHasAColumnAndUnknownOnesFollowByName) {
  Report report = ReadReport(kData + "hand_report.json");
  // hand_report.json: a ends 3 successes and 1 collision, b 3 successes
  // and 1 timeout. Wall-clock limits end none: no column for them.
  EXPECT_EQ(FormatTables(report, TableFormat::kCsv).find("Planner timeout"),
            std::string::npos);
  report.summary[1].outcomes.emplace_back("planner_timeout", 2);
  report.summary[0].outcomes.emplace_back("future_outcome", 1);
  const std::string csv = FormatTables(
      report, TableFormat::kCsv, TableLayout::kLong, ComputeColumns::kWall);
  EXPECT_NE(csv.find("Reached,Collided,Stuck,Timed out,Planner error,"
                     "Planner timeout,future outcome,best"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",1.023 / 1.023,3,0,0,1,0,2,0,"), std::string::npos);
  EXPECT_NE(csv.find(",0.204 / 0.204,3,1,0,0,0,0,1,"), std::string::npos);
}

TEST(Table, NumbersByHand) {
  const Report report = ReadReport(kData + "hand_report.json");
  ASSERT_EQ(report.summary.size(), 2u);  // One scenario: no "all" row.
  const SummaryRow& a = report.summary[0];
  const SummaryRow& b = report.summary[1];
  EXPECT_EQ(a.planner, "a");
  EXPECT_EQ(a.successes, 3);
  EXPECT_EQ(b.successes, 3);
  // Pairs both completed: 0 and 3. a: (10 + 11) / 2, b: (11 + 12) / 2.
  EXPECT_EQ(a.n_common, 2);
  EXPECT_DOUBLE_EQ(a.Metric("path_length_common_m"), 10.5);
  EXPECT_DOUBLE_EQ(b.Metric("path_length_common_m"), 11.5);
  // SPL: (9.5/10 + 11/12 + 0 + 10.5/11) / 4.
  EXPECT_NEAR(a.Metric("spl"), (9.5 / 10 + 11.0 / 12 + 10.5 / 11) / 4, 1e-12);
  EXPECT_DOUBLE_EQ(a.Metric("time_to_goal_s"), (12.0 + 14.0 + 13.0) / 3);
  EXPECT_EQ(a.Metric("collisions"), 1);
  ASSERT_EQ(report.comparisons.size(), 1u);
  const Comparison& c = report.comparisons[0];
  EXPECT_EQ(c.a_only, 1);  // Pair 1.
  EXPECT_EQ(c.b_only, 1);  // Pair 2.
  EXPECT_DOUBLE_EQ(c.mcnemar_p, 1.0);
  EXPECT_DOUBLE_EQ(c.path_median_diff_m, -1.0);
}

TEST(Table, WideLayoutAndSideBySideReports) {
  const Report report = ReadReport(kData + "hand_report.json");
  const std::string wide =
      FormatTables(report, TableFormat::kMarkdown, TableLayout::kWide);
  EXPECT_NE(wide.find("| a | 0.75 (4) | **0.705** |"), std::string::npos)
      << wide;
  const Report both = CombineReports({report, report}, {"old", "new"});
  const std::string table = FormatTables(both, TableFormat::kCsv);
  EXPECT_NE(table.find("s1,a@old,4,"), std::string::npos) << table;
  EXPECT_NE(table.find("s1,b@new,4,"), std::string::npos) << table;
}

TEST(Table, OffNavigableAndBarnColumnsWhenTheReportHasThem) {
  Report report = ReadReport(kData + "hand_report.json");
  // Without terrain regions or BARN scores, neither column.
  const std::string plain = FormatTables(report, TableFormat::kMarkdown);
  EXPECT_EQ(plain.find("Off-nav m"), std::string::npos);
  EXPECT_EQ(plain.find("BARN score"), std::string::npos);
  // a drives 0.4, 0, 0, 0.2 m off the navigable set (mean 0.15), b 1.0 m
  // in one episode (mean 0.25); BARN scores a: 0.5, 0.3, 0, 0.2 (mean
  // 0.25), b: 0.1 each.
  const double off_a[] = {0.4, 0.0, 0.0, 0.2};
  const double barn_a[] = {0.5, 0.3, 0.0, 0.2};
  for (EpisodeResult& e : report.episodes) {
    if (e.planner == "a") {
      e.nonnavigable_m = off_a[e.pair];
      e.barn_score = barn_a[e.pair];
    } else {
      e.nonnavigable_m = e.pair == 1 ? 1.0 : 0.0;
      e.barn_score = 0.1;
    }
  }
  report.context["scenarios"]["s1"]["regions"] = nlohmann::json::array(
      {{{"class", "road"}, {"polygon", {{0, 0}, {1, 0}, {1, 1}}}}});
  Summarize(&report);
  const std::string table = FormatTables(report, TableFormat::kMarkdown);
  EXPECT_NE(table.find("| Compute CPU p50/p95 ms | Off-nav m | BARN score |"),
            std::string::npos)
      << table;
  // Fewer metres off is best, a higher BARN score is best.
  EXPECT_NE(table.find("| **0.15** | **0.250** |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 0.25 | 0.100 |"), std::string::npos) << table;
}

}  // namespace
}  // namespace povbench
