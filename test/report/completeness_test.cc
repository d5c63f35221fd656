// A report of a run cut short says so: rows missing episodes read "n of N",
// the tables carry a note, and the count of what was asked for comes from
// the report's own context (pairs prepared x trials x planners).
#include "report/completeness.h"

#include <gtest/gtest.h>

#include "report/table.h"
#include "test/test_support.h"

namespace povbench {
namespace {

const std::string kData = testing::SourcePath("test/report/data/");

// hand_report.json (4 pairs of s1, planners a and b, one trial each) with
// the context a run writes: the pairs s1 prepared and the suite's echo.
Report WithRunContext(int pairs, int repeats_override) {
  Report report = ReadReport(kData + "hand_report.json");
  nlohmann::json prepared = nlohmann::json::array();
  for (int i = 0; i < pairs; ++i) {
    prepared.push_back({{"pair", i}});
  }
  report.context["scenarios"] = {{"s1", {{"pairs", prepared}}}};
  report.context["suite"] = {
      {"scenarios", {{{"document", {{"name", "s1"}, {"episodes", {}}}}}}}};
  if (repeats_override > 0) {
    report.context["suite"]["overrides"] = {
        {"episodes", {{"repeats", repeats_override}}}};
  }
  report.context["shard"] = "1/1";
  return report;
}

// Drops b's episodes of pairs 2 and 3 (an interrupted run).
void DropTwoOfB(Report* report) {
  std::erase_if(report->episodes, [](const EpisodeResult& e) {
    return e.planner == "b" && e.pair >= 2;
  });
  Summarize(report);
}

TEST(Completeness, AFinishedRunIsComplete) {
  const Completeness c = CompletenessOf(WithRunContext(4, 0));
  ASSERT_TRUE(c.known);
  EXPECT_EQ(c.expected, 8);  // 4 pairs x 1 trial x 2 planners.
  EXPECT_EQ(c.present, 8);
  EXPECT_FALSE(c.partial());
  EXPECT_EQ(PartialNote(c), "");
}

TEST(Completeness, CountsPairsTimesTrialsPerRow) {
  const Completeness c = CompletenessOf(WithRunContext(4, 3));
  ASSERT_TRUE(c.known);
  EXPECT_EQ(c.expected, 24);
  EXPECT_EQ((c.per_row.at({"s1", "a"})), 12);
  EXPECT_EQ((c.per_row.at({"all", "b"})), 12);
  EXPECT_TRUE(c.partial());  // 8 of 24 episodes present.
}

TEST(Completeness, UnknownForShardsAndReportsWithoutTheirPairs) {
  Report shard = WithRunContext(4, 0);
  shard.context["shard"] = "1/2";
  EXPECT_FALSE(CompletenessOf(shard).known);
  // hand_report.json as it is: no prepared pairs in its context.
  EXPECT_FALSE(CompletenessOf(ReadReport(kData + "hand_report.json")).known);
}

TEST(Completeness, PartialRowsAndTablesAreMarked) {
  Report report = WithRunContext(4, 0);
  DropTwoOfB(&report);
  EXPECT_EQ(PartialNote(CompletenessOf(report)).rfind("partial: 6 of 8", 0),
            0u);
  const std::string csv = FormatTables(report, TableFormat::kCsv);
  // a ran every pair, b two of four.
  EXPECT_NE(csv.find("s1,a,4,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("s1,b,2 of 4,"), std::string::npos) << csv;
  const std::string md = FormatTables(report, TableFormat::kMarkdown);
  EXPECT_EQ(md.rfind("> **partial: 6 of 8 episodes", 0), 0u) << md;
  EXPECT_EQ(FormatTables(report, TableFormat::kLatex).rfind("% partial:", 0),
            0u);
  const std::string wide =
      FormatTables(report, TableFormat::kCsv, TableLayout::kWide);
  EXPECT_NE(wide.find("(2 of 4)"), std::string::npos) << wide;
  // The finished run's tables have no mark.
  EXPECT_EQ(FormatTables(WithRunContext(4, 0), TableFormat::kMarkdown)
                .find("partial"),
            std::string::npos);
}

}  // namespace
}  // namespace povbench
