#include "planners/registry/registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

TEST(Registry, BuiltinsAreListedWithDocumentedParameters) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  for (const char* type : {"povnav", "idwa", "dwa"}) {
    const PlannerInfo* info = registry.Find(type);
    ASSERT_NE(info, nullptr) << type;
    EXPECT_FALSE(info->description.empty());
    for (const ParamSpec& p : info->params) {
      EXPECT_FALSE(p.doc.empty()) << type << "." << p.name;
      if (p.kind == ParamKind::kNumber || p.kind == ParamKind::kInteger) {
        EXPECT_LE(p.min_value, p.default_value) << type << "." << p.name;
        EXPECT_GE(p.max_value, p.default_value) << type << "." << p.name;
      }
    }
    // Every built-in can be made with its defaults.
    const PlannerContext context{CameraModel{CameraSpec{}}, RobotSpec{}, 0.1};
    EXPECT_NE(info->create(ResolveParams(info->params, {}, "f", "p"), context),
              nullptr);
  }
  EXPECT_EQ(registry.Find("astar"), nullptr);
}

TEST(Registry, UnknownTypeNamesTheKnownOnes) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  try {
    registry.Get("astar", "suite.json", "planners[2].type");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "suite.json");
    EXPECT_EQ(e.place(), "planners[2].type");
    EXPECT_THAT(e.problem(), HasSubstr("unknown planner \"astar\""));
    EXPECT_THAT(e.problem(), HasSubstr("povnav, idwa, dwa"));
  }
}

TEST(Params, DefaultsOverridesAndErrors) {
  const std::vector<ParamSpec> specs = {
      ParamSpec::Number("gain", 1.5, 0.0, 10.0, "a gain"),
      ParamSpec::Integer("samples", 11, 1, 100, "a count"),
      ParamSpec::Boolean("fast", false, "a switch"),
      ParamSpec::Choice("variant", {"full", "lite"}, "a choice"),
  };
  ParamValues v = ResolveParams(specs, nullptr, "f", "planners[0].params");
  EXPECT_EQ(v.Number("gain"), 1.5);
  EXPECT_EQ(v.Integer("samples"), 11);
  EXPECT_FALSE(v.Boolean("fast"));
  EXPECT_EQ(v.Choice("variant"), "full");
  v = ResolveParams(specs, {{"gain", 2}, {"fast", true}, {"variant", "lite"}},
                    "f", "p");
  EXPECT_EQ(v.Number("gain"), 2.0);
  EXPECT_TRUE(v.Boolean("fast"));
  EXPECT_EQ(v.Choice("variant"), "lite");
  EXPECT_EQ(v.ToJson(specs)["samples"], 11);

  auto problem = [&](const nlohmann::json& given) {
    try {
      ResolveParams(specs, given, "suite.json", "planners[0].params");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(problem({{"gian", 2}}),
              HasSubstr("planners[0].params.gian: unknown parameter \"gian\" "
                        "(known: gain, samples, fast, variant)"));
  EXPECT_THAT(
      problem({{"gain", 11}}),
      HasSubstr("planners[0].params.gain: value 11 is outside [0, 10]"));
  EXPECT_THAT(problem({{"samples", 2.5}}), HasSubstr("expected an integer"));
  EXPECT_THAT(problem({{"fast", 1}}), HasSubstr("expected true or false"));
  EXPECT_THAT(problem({{"variant", "heavy"}}),
              HasSubstr("expected one of full|lite"));
  EXPECT_THAT(problem({{"gain", "high"}}), HasSubstr("expected a number"));
  EXPECT_THAT(problem(nlohmann::json::array()), HasSubstr("must be an object"));
}

Observation ClearView(double goal_x, double goal_y) {
  static const CameraModel camera{CameraSpec{}};
  Observation o;
  o.camera = &camera;
  o.mask = cv::Mat(480, 640, CV_8U, cv::Scalar(255));
  o.goal_body = {goal_x, goal_y};
  return o;
}

TEST(Plugin, LoadsTheExampleLibraryAndRunsIt) {
  PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  registry.LoadPlugin(POVBENCH_PLUGIN_PATH);
  const PlannerInfo* info = registry.Find("goal-seeker");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->origin, POVBENCH_PLUGIN_PATH);
  ASSERT_EQ(info->params.size(), 2u);
  EXPECT_EQ(info->params[0].name, "gain");
  const PlannerContext context{CameraModel{CameraSpec{}}, RobotSpec{}, 0.1};
  auto planner = info->create(
      ResolveParams(info->params, {{"speed", 0.8}}, "f", "p"), context);
  EXPECT_TRUE(planner->needs().mask);
  EXPECT_FALSE(planner->needs().depth);
  // Goal ahead-left with the view clear: forward at 0.8 v_max, turning left
  // at gain x bearing.
  for (int tick = 0; tick < 5; ++tick) {
    const Action a = planner->Act(ClearView(5.0, 1.0), nullptr);
    EXPECT_NEAR(a.v, 0.8, 1e-12);
    EXPECT_NEAR(a.omega, std::atan2(1.0, 5.0), 1e-12);
  }
  // Goal behind: turn in place, saturated at omega_max.
  const Action behind = planner->Act(ClearView(-5.0, 0.1), nullptr);
  EXPECT_EQ(behind.v, 0.0);
  EXPECT_DOUBLE_EQ(behind.omega, 1.5);
  // An error inside the plugin is an exception naming it.
  Observation no_mask = ClearView(5.0, 0.0);
  no_mask.mask.release();
  EXPECT_THROW(planner->Act(no_mask, nullptr), std::runtime_error);
  // Registering it twice is refused.
  EXPECT_THROW(registry.LoadPlugin(POVBENCH_PLUGIN_PATH), InputError);
}

TEST(Plugin, AnotherAbiVersionIsRefused) {
  PlannerRegistry registry;
  try {
    registry.LoadPlugin(POVBENCH_BAD_PLUGIN_PATH);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), POVBENCH_BAD_PLUGIN_PATH);
    EXPECT_THAT(e.problem(), HasSubstr("plugin ABI version 999"));
    EXPECT_THAT(e.problem(), HasSubstr("speaks version 1"));
  }
  EXPECT_TRUE(registry.planners().empty());
}

TEST(Plugin, MissingLibraryIsAnInputError) {
  PlannerRegistry registry;
  try {
    registry.LoadPlugin("/nonexistent/libnothing.so");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("cannot load plugin"));
  }
}

}  // namespace
}  // namespace povbench
