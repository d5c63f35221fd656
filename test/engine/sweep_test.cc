// Suite sweeps: a planner entry's "sweep" expands into named variants, each
// with the fixed "params" plus one combination of the swept values.
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "engine/suite.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

// A suite document over one empty arena written beside it (paths in suites
// are relative to the suite file).
struct SuiteFile {
  std::string file;
  nlohmann::json doc;
};

SuiteFile SweepSuite(const std::string& dir_name, const nlohmann::json& entry) {
  const std::string dir = testing::TempDir(dir_name);
  std::ofstream(dir + "/arena.json") << testing::EmptyArena().dump();
  return {dir + "/suite.json",
          {{"schema", "povbench.suite/1"},
           {"name", "sweep"},
           {"scenarios", {"arena.json"}},
           {"planners", {entry}}}};
}

// The InputError `ParseSuiteOrScenario` throws for a suite with `entry`
// (a test failure when it throws none).
InputError ErrorOf(const std::string& dir_name, const nlohmann::json& entry) {
  const SuiteFile s = SweepSuite(dir_name, entry);
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  try {
    ParseSuiteOrScenario(s.doc, s.file, registry);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << entry.dump();
  return InputError("", "", "");
}

TEST(Sweep, TwoByThreeExpandsIntoSixNamedVariants) {
  // Fixed params: variant and w_persist (not swept), and w1, which the
  // sweep must override.
  const nlohmann::json entry = nlohmann::json::parse(R"({
      "name": "hog", "type": "povnav",
      "params": {"variant": "pog", "w_persist": 0.25, "w1": 9},
      "sweep": {"w1": [0.2, 0.5], "w2": [1, 2, 4]}})");
  const SuiteFile s = SweepSuite("sweep6", entry);
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const Suite suite = ParseSuiteOrScenario(s.doc, s.file, registry);

  // By hand: 2 values of w1 times 3 of w2 = 6 combinations; the last key
  // (w2) varies fastest; doubles print as with `<<` (0.2, 0.5), integers as
  // JSON (1, 2, 4); the label is `name[w1=..,w2=..]` with the entry's name.
  struct Expected {
    std::string name;
    double w1;
    double w2;
  };
  const std::vector<Expected> expected = {
      {"hog[w1=0.2,w2=1]", 0.2, 1}, {"hog[w1=0.2,w2=2]", 0.2, 2},
      {"hog[w1=0.2,w2=4]", 0.2, 4}, {"hog[w1=0.5,w2=1]", 0.5, 1},
      {"hog[w1=0.5,w2=2]", 0.5, 2}, {"hog[w1=0.5,w2=4]", 0.5, 4}};
  ASSERT_EQ(suite.planners.size(), 6u);
  for (size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(expected[i].name);
    const PlannerVariant& v = suite.planners[i];
    EXPECT_EQ(v.name, expected[i].name);
    EXPECT_EQ(v.type, "povnav");
    // The params as given after the sweep: the fixed ones, w1 replaced.
    const nlohmann::json params = {{"variant", "pog"},
                                   {"w_persist", 0.25},
                                   {"w1", expected[i].w1},
                                   {"w2", expected[i].w2}};
    EXPECT_EQ(v.params, params) << v.params.dump();
    // Resolved: the swept and fixed values, and the defaults elsewhere
    // (footprint_margin 0.30, max_shift 3 as povnav declares them).
    EXPECT_DOUBLE_EQ(v.values.Number("w1"), expected[i].w1);
    EXPECT_DOUBLE_EQ(v.values.Number("w2"), expected[i].w2);
    EXPECT_DOUBLE_EQ(v.values.Number("w_persist"), 0.25);
    EXPECT_EQ(v.values.Choice("variant"), "pog");
    EXPECT_DOUBLE_EQ(v.values.Number("footprint_margin"), 0.30);
    EXPECT_EQ(v.values.Integer("max_shift"), 3);
  }
}

TEST(Sweep, WithoutANameTheVariantsTakeTheDefaultName) {
  // povnav's default suite name is "povnav" (DefaultVariantName); one
  // swept key of one value gives one variant, still labelled.
  const SuiteFile s = SweepSuite(
      "sweep-default", {{"type", "povnav"}, {"sweep", {{"w2", {0.5}}}}});
  const Suite suite =
      ParseSuiteOrScenario(s.doc, s.file, PlannerRegistry::WithBuiltins());
  ASSERT_EQ(suite.planners.size(), 1u);
  EXPECT_EQ(suite.planners[0].name, "povnav[w2=0.5]");
  EXPECT_DOUBLE_EQ(suite.planners[0].values.Number("w2"), 0.5);
  EXPECT_DOUBLE_EQ(suite.planners[0].values.Number("w1"), 1.0);  // Default.
}

TEST(Sweep, AnUnknownParameterIsAnErrorNamingTheSweep) {
  const InputError e = ErrorOf("sweep-unknown", nlohmann::json::parse(R"({
          "name": "hog", "type": "povnav", "params": {"w1": 1},
          "sweep": {"w2": [1, 2], "w9": [0.1, 0.2]}})"));
  EXPECT_THAT(e.file(), HasSubstr("suite.json"));
  // The place is where w9 is written: in the sweep, not in params.
  EXPECT_EQ(e.place(), "planners[0].sweep.w9");
  EXPECT_THAT(e.problem(), HasSubstr("unknown parameter \"w9\""));
  EXPECT_THAT(std::string(e.what()),
              HasSubstr("suite.json: planners[0].sweep.w9: unknown parameter"));
}

TEST(Sweep, AnOutOfRangeValueIsAnErrorNamingTheSweep) {
  // povnav's w1 lies in [0, 100].
  const InputError e = ErrorOf(
      "sweep-range", {{"type", "povnav"}, {"sweep", {{"w1", {1, 500}}}}});
  EXPECT_EQ(e.place(), "planners[0].sweep.w1");
  EXPECT_THAT(e.problem(), HasSubstr("500"));
}

TEST(Sweep, AnEmptyListIsAnError) {
  const InputError e =
      ErrorOf("sweep-empty",
              {{"type", "povnav"},
               {"sweep", {{"w1", {0.2}}, {"w2", nlohmann::json::array()}}}});
  EXPECT_EQ(e.place(), "planners[0].sweep.w2");
  EXPECT_THAT(e.problem(), HasSubstr("at least one value"));
  EXPECT_THAT(std::string(e.what()),
              HasSubstr("suite.json: planners[0].sweep.w2"));
}

TEST(Sweep, AValueThatIsNotAListIsAnError) {
  const InputError e =
      ErrorOf("sweep-scalar", {{"type", "povnav"}, {"sweep", {{"w1", 0.5}}}});
  EXPECT_EQ(e.place(), "planners[0].sweep.w1");
  EXPECT_THAT(e.problem(), HasSubstr("expected an array"));
}

}  // namespace
}  // namespace povbench
