// A plugin's planner list is checked field by field before anything is
// made from it: every defect is one InputError naming the plugin, the
// planner and the field (the red-team cases: NULL and non-UTF-8 names,
// duplicates, non-finite numbers, defaults outside their range).
#include "planners/registry/plugin_metadata.h"

#include <cmath>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

void* Create(const double*, char*, size_t) {
  return nullptr;
}
int Act(void*, const PovbenchObservation*, PovbenchAction*, char*, size_t) {
  return 0;
}
void Destroy(void*) {}

PovbenchPlannerInfo Planner(const char* type, const PovbenchParam* params,
                            size_t count) {
  PovbenchPlannerInfo p{};
  p.type = type;
  p.description = "a planner";
  p.params = params;
  p.param_count = count;
  p.create = Create;
  p.act = Act;
  p.destroy = Destroy;
  return p;
}

// The problem CheckPluginMetadata reports, or "" when it accepts.
std::string Problem(const PovbenchPlannerInfo* infos, size_t count) {
  try {
    CheckPluginMetadata(infos, count, "libp.so");
    return "";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "libp.so");
    EXPECT_EQ(e.place(), "povbench_plugin_planners");
    return e.problem();
  }
}

TEST(PluginMetadata, AWellFormedListPasses) {
  const PovbenchParam params[] = {{"gain", 1.0, 0.0, 5.0, "how hard"},
                                  {"r\xC3\xA9sum\xC3\xA9", 0.0, 0.0, 0.0,
                                   nullptr}};  // UTF-8 "résumé", no doc.
  const PovbenchPlannerInfo infos[] = {Planner("a", params, 2),
                                       Planner("b", nullptr, 0)};
  EXPECT_EQ(Problem(infos, 2), "");
  EXPECT_EQ(Problem(nullptr, 0), "");
}

TEST(PluginMetadata, StringsAreRequiredUtf8AndBounded) {
  PovbenchPlannerInfo p = Planner(nullptr, nullptr, 0);
  EXPECT_EQ(Problem(&p, 1), "planner 0: type is NULL");
  p.type = "";
  EXPECT_EQ(Problem(&p, 1), "planner 0: type is empty");
  p.type = "bad\xFF";
  EXPECT_EQ(Problem(&p, 1), "planner 0: type is not valid UTF-8");
  p.type = "tab\ttype\x01";
  EXPECT_EQ(Problem(&p, 1), "planner 0: type holds control characters");
  const std::string long_name(kMaxPluginNameBytes + 1, 'x');
  p.type = long_name.c_str();
  EXPECT_EQ(Problem(&p, 1), "planner 0: type is longer than 64 bytes");
  p.type = "ok";
  p.description = "\xC0\xAF";  // An overlong '/'.
  EXPECT_EQ(Problem(&p, 1),
            "planner 0 (\"ok\"): description is not valid UTF-8");
  p.description = nullptr;  // Optional.
  EXPECT_EQ(Problem(&p, 1), "");
}

TEST(PluginMetadata, ParametersAreNamedOnceAndFiniteInTheirRange) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto one = [&](PovbenchParam q) {
    const PovbenchPlannerInfo p = Planner("t", &q, 1);
    return Problem(&p, 1);
  };
  EXPECT_EQ(one({nullptr, 0, 0, 1, ""}),
            "planner 0 (\"t\"): params[0].name is NULL");
  EXPECT_EQ(one({"k", nan, 0, 1, ""}),
            "planner 0 (\"t\"): params[0] (\"k\").default_value is not finite");
  EXPECT_EQ(one({"k", 0, -inf, 1, ""}),
            "planner 0 (\"t\"): params[0] (\"k\").min_value is not finite");
  EXPECT_EQ(one({"k", 2, 0, 1, ""}),
            "planner 0 (\"t\"): params[0] (\"k\") needs min <= default <= "
            "max (min 0, default 2, max 1)");
  EXPECT_EQ(one({"k", 0.5, 1, 0, ""}),
            "planner 0 (\"t\"): params[0] (\"k\") needs min <= default <= "
            "max (min 1, default 0.5, max 0)");
  EXPECT_EQ(one({"k", 0, 0, 1, "doc\xFE"}),
            "planner 0 (\"t\"): params[0] (\"k\").doc is not valid UTF-8");
  const PovbenchParam twice[] = {{"k", 0, 0, 1, ""}, {"k", 0, 0, 1, ""}};
  const PovbenchPlannerInfo p = Planner("t", twice, 2);
  EXPECT_EQ(Problem(&p, 1),
            "planner 0 (\"t\"): params[1] (\"k\").name is declared twice");
}

TEST(PluginMetadata, ListsFunctionsAndCountsAreChecked) {
  PovbenchPlannerInfo p = Planner("t", nullptr, 3);
  EXPECT_EQ(Problem(&p, 1),
            "planner 0 (\"t\"): params the list is NULL for 3 parameters");
  p = Planner("t", nullptr, 0);
  p.act = nullptr;
  EXPECT_EQ(Problem(&p, 1),
            "planner 0 (\"t\"): create/act/destroy a "
            "function is NULL");
  const PovbenchPlannerInfo same[] = {Planner("t", nullptr, 0),
                                      Planner("t", nullptr, 0)};
  EXPECT_EQ(Problem(same, 2), "planner 1 (\"t\"): type is declared twice");
  EXPECT_THAT(Problem(nullptr, 2), HasSubstr("returned no list (NULL)"));
  EXPECT_THAT(Problem(same, kMaxPluginPlanners + 1),
              HasSubstr("more than the limit of 1000"));
}

}  // namespace
}  // namespace povbench
