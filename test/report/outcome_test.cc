// The outcome table (report/outcome.h): one row per outcome (the compiler
// checks that much), unique names and labels, names that read back, and
// the report schema's list of outcomes equal to it.
#include "report/outcome.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

std::vector<std::string> TableNames() {
  std::vector<std::string> names;
  for (const OutcomeDef& o : kOutcomes) {
    names.emplace_back(o.name);
  }
  return names;
}

TEST(Outcomes, EveryNameAndLabelIsUniqueAndEveryNameReadsBack) {
  std::set<std::string_view> names, labels;
  for (const OutcomeDef& o : kOutcomes) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    EXPECT_TRUE(labels.insert(o.label).second) << o.label;
    EXPECT_EQ(OutcomeFromName(std::string(o.name)), o.outcome);
    EXPECT_EQ(OutcomeName(o.outcome), o.name);
    EXPECT_EQ(&Describe(o.outcome), &o);
  }
  EXPECT_EQ(kOutcomes.size(), static_cast<size_t>(Outcome::kCount));
  EXPECT_EQ(FindOutcome("crashed"), nullptr);
  EXPECT_THROW(OutcomeFromName("crashed"), std::invalid_argument);
}

// Gymnasium's split, as docs/python.md states it: a limit of time (the
// episode's, or a wall-clock limit) truncates; the rest terminate.
TEST(Outcomes, OnlyTimeLimitsTruncateAnEnvEpisode) {
  std::vector<std::string> truncating;
  for (const OutcomeDef& o : kOutcomes) {
    if (o.env_end == EnvEnd::kTruncated) {
      truncating.emplace_back(o.name);
    }
  }
  EXPECT_EQ(truncating,
            (std::vector<std::string>{"timeout", "planner_timeout"}));
}

TEST(Outcomes, TheReportSchemaListsExactlyTheTablesOutcomes) {
  std::ifstream in(testing::SourcePath("docs/schemas/report.schema.json"));
  const nlohmann::json schema = nlohmann::json::parse(in);
  std::vector<std::string> listed = schema.at("definitions")
                                        .at("episode")
                                        .at("properties")
                                        .at("outcome")
                                        .at("enum");
  std::vector<std::string> names = TableNames();
  std::sort(listed.begin(), listed.end());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(listed, names);
}

}  // namespace
}  // namespace povbench
