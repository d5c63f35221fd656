// `povnav` and `i-dwa` are the paper's planners: their default
// configurations have every povbench addition off, and the `+` variants
// switch each of them on.
#include <fstream>

#include <gtest/gtest.h>

#include "planners/idwa/idwa_planner.h"
#include "planners/povnav/povnav_config.h"
#include "planners/povnav/povnav_planner.h"

namespace povbench {
namespace {

const VariantSpec& Variant(const std::vector<VariantSpec>& variants,
                           const std::string& name) {
  for (const VariantSpec& v : variants) {
    if (v.name == name) {
      return v;
    }
  }
  throw std::logic_error("no variant " + name);
}

TEST(PaperDefaults, PovNavHasEveryAdditionOff) {
  const PovNavConfig c;
  EXPECT_EQ(c.variant, PovNavVariant::kFull);
  EXPECT_EQ(c.w_persist, 0.0);      // No HOG persistence, no memory.
  EXPECT_EQ(c.min_subgoal, 0.0);    // Any horizon pixel is a sub-goal.
  EXPECT_FALSE(c.feasible_pareto);  // Remark 1: the whole horizon.
  EXPECT_FALSE(c.servo_jacobian);   // The plain PD on phi.
  EXPECT_EQ(c.phi_stop, 0.0);       // v from lambda only.
  EXPECT_EQ(c.min_turn_radius, 0.0);
  EXPECT_EQ(c.behind_hysteresis, 0.0);
  EXPECT_FALSE(c.blocked_turn);
  EXPECT_FALSE(c.safety);
  EXPECT_EQ(c.safety_memory, 0.0);
  EXPECT_EQ(c.final_approach, 0.0);
  EXPECT_EQ(c.mask.mask_median, 0);
  // The authors' code: at most 0.5 m/s, and 0.4 /s times the goal distance.
  EXPECT_EQ(c.max_speed, 0.5);
  EXPECT_EQ(c.goal_speed_gain, 0.4);
  // The paper's variant is named after it and takes the defaults.
  const std::vector<VariantSpec> variants = PovNavPlanner::DefaultVariants();
  EXPECT_EQ(variants.front().name, "povnav");
  EXPECT_TRUE(variants.front().params.empty());
}

TEST(PaperDefaults, PovNavPlusIsThePaperReadingWithTheAdditionsKept) {
  // povnav+ is povnav with exactly the additions scripts/select_additions
  // kept on the tuning maps (reports/tuning/povnav_plus_additions.json).
  std::ifstream in(std::string(POVBENCH_SOURCE_DIR) +
                   "/reports/tuning/povnav_plus_additions.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json kept = nlohmann::json::parse(in);
  const nlohmann::json plus =
      Variant(PovNavPlanner::DefaultVariants(), "povnav+").params;
  EXPECT_EQ(plus, kept);
  EXPECT_FALSE(plus.empty()) << "no addition kept: povnav+ would be povnav";
  const PovNavConfig c = PovNavConfig::Table().FromJson(plus);
  EXPECT_EQ(c.variant, PovNavVariant::kFull);
}

TEST(PaperDefaults, EachReadingIsTheFullPlannerWithOneRuleChanged) {
  const auto variants = PovNavPlanner::DefaultVariants();
  auto config = [&](const char* name) {
    return PovNavConfig::Table().FromJson(Variant(variants, name).params);
  };
  EXPECT_EQ(config("povnav-reachable").variant,
            PovNavVariant::kReachableMember);
  EXPECT_TRUE(config("povnav-feasible").feasible_pareto);
  EXPECT_EQ(config("povnav-feasible").variant, PovNavVariant::kFull);
  EXPECT_EQ(config("povnav-no-pareto").variant, PovNavVariant::kNoPareto);
  EXPECT_EQ(config("povnav-authors").variant, PovNavVariant::kAuthors);
  // No reading switches an addition on.
  for (const char* name :
       {"povnav-reachable", "povnav-feasible", "povnav-no-pareto"}) {
    const PovNavConfig c = config(name);
    EXPECT_EQ(c.w_persist, 0.0) << name;
    EXPECT_EQ(c.min_subgoal, 0.0) << name;
    EXPECT_FALSE(c.servo_jacobian) << name;
    EXPECT_FALSE(c.safety) << name;
    EXPECT_EQ(c.final_approach, 0.0) << name;
    EXPECT_EQ(c.behind_hysteresis, 0.0) << name;
  }
}

TEST(PaperDefaults, IdwaHasNoMemoryAndIdwaPlusHasOne) {
  const IdwaConfig c;
  EXPECT_EQ(c.memory, 0.0);
  EXPECT_EQ(c.mask.mask_median, 0);
  const std::vector<VariantSpec> variants = IdwaPlanner::DefaultVariants();
  EXPECT_EQ(variants.front().name, "i-dwa");
  EXPECT_TRUE(variants.front().params.empty());
  const IdwaConfig plus =
      IdwaConfig::Table().FromJson(Variant(variants, "i-dwa+").params);
  EXPECT_GT(plus.memory, 0.0);
}

}  // namespace
}  // namespace povbench
