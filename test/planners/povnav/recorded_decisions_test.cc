// The reading `reachable_member` (povnav-reachable) is the rule `povnav`
// followed before the paper's reading replaced it: among the whole
// horizon's Pareto set, the best-scoring member whose own horizon pixel a
// footprint-safe path reaches. Its decisions on recorded frames must stay
// exactly what that code decided: test/planners/povnav/recorded_decisions.txt
// was written by it (POVBENCH_RECORD_DECISIONS=1 rewrites the file; only do
// that on purpose). For every frame, goal and a second tick it holds the
// action as exact hexadecimal doubles, the mode and the HOG's pixel.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "planners/povnav/povnav_planner.h"
#include "world/scenario/scenario.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {
namespace {

// The reading the file was recorded with: the variant povnav-reachable's
// parameters.
nlohmann::json ReachableMember() {
  for (const VariantSpec& v : PovNavPlanner::DefaultVariants()) {
    if (v.name == "povnav-reachable") {
      return v.params;
    }
  }
  throw std::logic_error("no variant povnav-reachable");
}

std::string Hex(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

std::string Describe(const Action& a, const PlannerTrace& trace) {
  std::string out = Hex(a.v) + " " + Hex(a.omega);
  const auto mode = trace.notes.find("mode");
  out += " " + (mode == trace.notes.end() ? std::string("-") : mode->second);
  for (const TracePoint& p : trace.points) {
    if (p.name == "hog") {
      out += " hog " + std::to_string(static_cast<int>(p.point.x())) + "," +
             std::to_string(static_cast<int>(p.point.y()));
    }
  }
  return out;
}

// Decisions from poses on a lattice over env1, env3 and env5, heading all
// round, for three goals (ahead-left, beside, behind), at rest and then
// moving at the first command.
std::string RecordDecisions() {
  std::ostringstream out;
  for (const char* env : {"env1", "env3", "env5"}) {
    const Scenario scenario = LoadScenario(std::string(POVBENCH_SOURCE_DIR) +
                                           "/scenarios/" + env + ".json");
    const TerrainMap terrain(scenario);
    const CameraModel camera(scenario.camera);
    CameraRenderer renderer(scenario.camera);
    const PlannerContext context{camera, scenario.robot,
                                 1.0 / scenario.robot.control_rate};
    double yaw = 0.3;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const Pose2 pose{30.0 * (i + 0.5) / 4, 30.0 * (j + 0.37) / 4,
                         std::remainder(yaw, 2.0 * M_PI)};
        yaw += 2.399963;
        const World world(scenario, pose);
        CameraFrame frame;
        renderer.Render(world, terrain, &frame);
        const cv::Mat mask = NavigabilityMask(frame.labels, scenario.navigable);
        for (const Eigen::Vector2d& goal :
             {Eigen::Vector2d(8.0, 3.0), Eigen::Vector2d(2.0, -6.0),
              Eigen::Vector2d(-5.0, 1.0)}) {
          PovNavPlanner planner(
              PovNavConfig::Table().FromJson(ReachableMember()), context);
          Observation o;
          o.camera = &camera;
          o.mask = mask;
          o.dt = context.control_dt;
          o.robot = scenario.robot;
          o.goal_body = goal;
          std::string line = std::string(env) + " " + std::to_string(i) + "," +
                             std::to_string(j) + " goal " +
                             std::to_string(goal.x()) + "," +
                             std::to_string(goal.y());
          for (int tick = 0; tick < 2; ++tick) {
            PlannerTrace trace;
            const Action a = planner.Act(o, &trace);
            line += " | " + Describe(a, trace);
            o.v = a.v;
            o.omega = a.omega;
            o.time += o.dt;
          }
          out << line << "\n";
        }
      }
    }
  }
  return out.str();
}

TEST(PovNavRecordedDecisions, ReachableMemberIsTheRuleOfBefore) {
  const std::string file = std::string(POVBENCH_SOURCE_DIR) +
                           "/test/planners/povnav/recorded_decisions.txt";
  const std::string got = RecordDecisions();
  if (std::getenv("POVBENCH_RECORD_DECISIONS") != nullptr) {
    std::ofstream(file) << got;
    GTEST_SKIP() << "rewrote " << file;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::istringstream actual(got);
  std::string want_line, got_line;
  int lines = 0, servoing = 0;
  while (std::getline(in, want_line)) {
    ASSERT_TRUE(std::getline(actual, got_line)) << "missing: " << want_line;
    EXPECT_EQ(got_line, want_line);
    ++lines;
    servoing += got_line.find(" servo") != std::string::npos;
  }
  EXPECT_FALSE(std::getline(actual, got_line)) << "extra: " << got_line;
  EXPECT_EQ(lines, 3 * 16 * 3);
  // Enough of them followed a path to mean something (the rest are
  // mostly the rule's "blocked", which is what it is recorded for).
  EXPECT_GE(servoing, 20);
}

}  // namespace
}  // namespace povbench
