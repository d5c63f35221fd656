#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "planners/dwa/critics.h"
#include "planners/dwa/dwa_planner.h"
#include "planners/idwa/idwa_planner.h"
#include "planners/povnav/povnav_planner.h"
#include "planners/registry/registry.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

// The registry's specs of `type` against a default-constructed Config:
// same names in the table's order, defaults equal to the members.
template <typename Config>
void ExpectSpecsMatchDefaults(const std::string& type) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const PlannerInfo* info = registry.Find(type);
  ASSERT_NE(info, nullptr);
  const nlohmann::json defaults = Config::Table().ToJson(Config{});
  ASSERT_EQ(info->params.size(), defaults.size()) << type;
  for (const ParamSpec& s : info->params) {
    ASSERT_TRUE(defaults.contains(s.name)) << type << "." << s.name;
    EXPECT_EQ(s.DefaultJson(), defaults[s.name]) << type << "." << s.name;
  }
}

TEST(Config, RegistryDefaultsAreTheConfigsMembers) {
  ExpectSpecsMatchDefaults<PovNavConfig>("povnav");
  ExpectSpecsMatchDefaults<IdwaConfig>("idwa");
  ExpectSpecsMatchDefaults<DwaFullConfig>("dwa");
  // A few by hand, so that a default moved into the wrong member shows.
  EXPECT_EQ(PovNavConfig{}.w2, 1.0);
  EXPECT_EQ(PovNavConfig{}.lambda_stop, 0.0);
  EXPECT_EQ(IdwaConfig{}.dwa.sim_time, 1.5);
  EXPECT_EQ(DwaFullConfig{}.dwa.sim_time, 2.0);
  EXPECT_EQ(IdwaConfig{}.dwa.heading_weight, 0.2);
  EXPECT_EQ(IdwaConfig{}.dwa.clearance_weight, 0.1);
  EXPECT_EQ(DwaFullConfig{}.dwa.heading_weight, 0.35);
  EXPECT_EQ(DwaFullConfig{}.radius, 6.0);
}

template <typename Config>
void ExpectRoundTrip(const nlohmann::json& changes) {
  const Config c = Config::Table().FromJson(changes);
  c.Validate();
  const nlohmann::json j = Config::Table().ToJson(c);
  for (auto it = changes.begin(); it != changes.end(); ++it) {
    EXPECT_EQ(j[it.key()], it.value()) << it.key();
  }
  EXPECT_EQ(Config::Table().ToJson(Config::Table().FromJson(j)), j);
}

TEST(Config, JsonRoundTrips) {
  ExpectRoundTrip<PovNavConfig>({{"variant", "hog_direct"},
                                 {"w1", 3.5},
                                 {"mask_median", 2},
                                 {"safety", false}});
  ExpectRoundTrip<IdwaConfig>(
      {{"heading_weight", 0.7}, {"mask_median", 1}, {"memory", 0.0}});
  ExpectRoundTrip<DwaFullConfig>(
      {{"v_samples", 5}, {"critics", "velocity,heading"}, {"radius", 3.0}});
  const IdwaConfig c = IdwaConfig::Table().FromJson({{"mask_median", 3}});
  EXPECT_EQ(c.mask.mask_median, 3);
  EXPECT_EQ(c.dwa.heading_weight, 0.2);  // Untouched: the default.
}

TEST(Config, ValidateNamesTheFieldAndItsRange) {
  PovNavConfig p;
  p.w1 = 200.0;
  try {
    p.Validate();
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "w1");
    EXPECT_THAT(e.problem(), HasSubstr("is outside [0, 100]"));
  }
  IdwaConfig i;
  i.mask.mask_median = 9;
  EXPECT_THROW(i.Validate(), ParamError);
  DwaFullConfig d;
  d.dwa.critics = "heading,speed";
  try {
    d.Validate();
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "critics");
    EXPECT_THAT(e.problem(), HasSubstr("\"speed\""));
    EXPECT_THAT(e.problem(), HasSubstr("heading, clearance, velocity"));
  }
}

TEST(Config, SuiteErrorsNameTheFileAndPath) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const std::vector<ParamSpec> specs = registry.Find("povnav")->params;
  try {
    ResolveParams(specs, {{"w1", 200}}, "suite.json", "planners[2].params");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("planners[2].params.w1: value 200 is outside "
                          "[0, 100]"));
  }
  try {
    ResolveParams(registry.Find("idwa")->params, {{"critics", "fast"}},
                  "suite.json", "planners[1].params");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "planners[1].params.critics");
    EXPECT_THAT(e.problem(), HasSubstr("unknown name \"fast\" (known: "
                                       "heading, clearance, velocity)"));
  }
}

TEST(Config, EachPlannerNamesItsDefaultVariants) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  EXPECT_EQ(registry.Find("povnav")->DefaultVariantName(), "povnav");
  EXPECT_EQ(registry.Find("idwa")->DefaultVariantName(), "i-dwa");
  EXPECT_EQ(registry.Find("dwa")->DefaultVariantName(), "dwa-full");
  PlannerInfo plugin;
  plugin.type = "goal-seeker";
  EXPECT_EQ(plugin.DefaultVariantName(), "goal-seeker");
}

TEST(Config, CriticsEchoOnlyWhenSet) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const std::vector<ParamSpec>& specs = registry.Find("dwa")->params;
  EXPECT_FALSE(
      ResolveParams(specs, {}, "f", "p").ToJson(specs).contains("critics"));
  EXPECT_EQ(ResolveParams(specs, {{"critics", "heading"}}, "f", "p")
                .ToJson(specs)["critics"],
            "heading");
}

}  // namespace
}  // namespace povbench

namespace povbench {
namespace {

TEST(Config, JointRulesNameBothFields) {
  // lambda_stop must lie nearer than lambda0: each alone is in its range.
  try {
    PovNavConfig::Table()
        .FromJson({{"lambda_stop", 3.0}, {"lambda0", 2.5}})
        .Validate();
    ADD_FAILURE() << "lambda_stop 3 >= lambda0 2.5 was accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.name(), "lambda_stop");
    EXPECT_EQ(e.problem(),
              "must lie nearer than lambda0 (lambda_stop = 3.0, lambda0 = "
              "2.5)");
  }
  EXPECT_NO_THROW(
      PovNavConfig::Table().FromJson({{"lambda_stop", 1.0}}).Validate());
}

}  // namespace
}  // namespace povbench
