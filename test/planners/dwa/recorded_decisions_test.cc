// i-DWA's and the full-knowledge DWA's decisions on recorded frames must
// stay exactly what they were before they were made faster:
// test/planners/dwa/recorded_decisions.txt was written by the DWA code of that
// time (POVBENCH_RECORD_DECISIONS=1 rewrites it; only do that on purpose). For
// each frame and starting velocity it holds the action and a digest of
// every candidate's clearance, collision time, rejection and score, as
// exact hexadecimal doubles.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "planners/dwa/dwa_core.h"
#include "planners/idwa/image_obstacles.h"
#include "planners/motion/obstacle_field.h"
#include "planners/vision/horizon.h"
#include "world/scenario/scenario.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {
namespace {

std::string Hex(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

// FNV-1a over the candidates' bytes that decide the choice.
std::string Digest(const dwa::DwaDecision& d) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&h](const void* data, size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
  };
  for (const dwa::Candidate& c : d.candidates) {
    add(&c.v, sizeof c.v);
    add(&c.omega, sizeof c.omega);
    add(&c.clearance, sizeof c.clearance);
    add(&c.collision_time, sizeof c.collision_time);
    const int rejected = c.rejection == dwa::Rejection::kCollision;
    add(&rejected, sizeof rejected);
    add(&c.score, sizeof c.score);
  }
  for (double x : d.critic_values) {
    add(&x, sizeof x);
  }
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx",
                static_cast<unsigned long long>(h));
  return buffer;
}

std::string Line(const std::string& what, const dwa::DwaDecision& d) {
  return what + " " + d.mode + " " + Hex(d.action.v) + " " +
         Hex(d.action.omega) + " best " + std::to_string(d.best) + " " +
         Digest(d);
}

// Decisions from poses on a lattice over env3 and env5, heading all round,
// for the goal 8 m ahead and 3 m to the left, at rest and moving.
std::string RecordDecisions() {
  std::ostringstream out;
  dwa::DwaConfig idwa;  // i-DWA's weights (scenarios use its defaults).
  idwa.heading_weight = 0.2;
  idwa.clearance_weight = 0.1;
  const dwa::DwaConfig full;
  for (const char* env : {"env3", "env5"}) {
    const Scenario scenario = LoadScenario(std::string(POVBENCH_SOURCE_DIR) +
                                           "/scenarios/" + env + ".json");
    const TerrainMap terrain(scenario);
    const CameraModel camera(scenario.camera);
    CameraRenderer renderer(scenario.camera);
    double yaw = 0.3;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const Pose2 pose{30.0 * (i + 0.5) / 4, 30.0 * (j + 0.37) / 4,
                         std::remainder(yaw, 2.0 * M_PI)};
        yaw += 2.399963;
        const World world(scenario, pose);
        CameraFrame frame;
        renderer.Render(world, terrain, &frame);
        std::vector<int> psi;
        VisualHorizon(NavigabilityMask(frame.labels, scenario.navigable), &psi);
        const motion::PointObstacleField points(
            idwa::ImageObstaclePoints(psi, frame.depth, camera));
        std::vector<Shape> shapes;
        for (const ObstaclePiece& p : world.ObstaclesNear(pose.xy(), 6.0)) {
          shapes.push_back(p.shape.InFrameOf(pose));
        }
        const motion::ShapeObstacleField truth(std::move(shapes));
        const Eigen::Vector2d goal(8.0, 3.0);
        for (const auto& [v, omega] :
             {std::pair{0.0, 0.0}, {0.5, 0.3}, {0.9, -0.5}}) {
          const std::string at = std::string(env) + " " + std::to_string(i) +
                                 "," + std::to_string(j) + " v " +
                                 std::to_string(v) + " w " +
                                 std::to_string(omega);
          out << Line(at + " idwa", dwa::Decide(idwa, scenario.robot, v, omega,
                                                0.1, goal, 0.3, points))
              << "\n";
          out << Line(at + " dwa", dwa::Decide(full, scenario.robot, v, omega,
                                               0.1, goal, 0.3, truth))
              << "\n";
        }
      }
    }
  }
  return out.str();
}

TEST(RecordedDecisions, SameAsBeforeTheSpeedUp) {
  const std::string file = std::string(POVBENCH_SOURCE_DIR) +
                           "/test/planners/dwa/recorded_decisions.txt";
  const std::string got = RecordDecisions();
  if (std::getenv("POVBENCH_RECORD_DECISIONS") != nullptr) {
    std::ofstream(file) << got;
    GTEST_SKIP() << "rewrote " << file;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::istringstream actual(got);
  std::string want_line, got_line;
  int lines = 0, arcs = 0;
  while (std::getline(in, want_line)) {
    ASSERT_TRUE(std::getline(actual, got_line)) << "missing: " << want_line;
    EXPECT_EQ(got_line, want_line);
    ++lines;
    arcs += got_line.find(" arc ") != std::string::npos;
  }
  EXPECT_FALSE(std::getline(actual, got_line)) << "extra: " << got_line;
  EXPECT_EQ(lines, 2 * 16 * 3 * 2);
  // Enough of them chose an arc among obstacles to mean something.
  EXPECT_GE(arcs, lines / 2);
}

}  // namespace
}  // namespace povbench
