#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/json_node.h"
#include "common/scenario_geometry.h"
#include "world/geometry/geometry.h"
#include "world/geometry/robot_spec.h"
#include "world/geometry/shape.h"
#include "world/scenario/semantic_classes.h"
#include "world/sensors/camera_model.h"
#include "world/sensors/laser_scan.h"

namespace povbench {

// A scenario (`povbench.scenario/1`, docs/formats.md) as validated
// structs. LoadScenario() reads and checks a file, runs the generators and
// leaves every obstacle explicit, so the rest of povbench never sees the
// generator again.

inline constexpr const char* kScenarioSchema = "povbench.scenario/1";

// A moving obstacle follows its waypoints at constant speed: with `loop` it
// goes round the closed polygon of waypoints, without it goes back and
// forth along the open polyline.
struct Motion {
  std::vector<Eigen::Vector2d> waypoints;
  double speed = 0.5;
  bool loop = true;
};

// An obstacle: its shape at its initial place, and what it is.
struct Obstacle {
  Shape shape;
  double height = 1.0;
  uint8_t class_id = 0;
  std::optional<Motion> motion;
  std::string source;  // JSON path it came from, for messages.

  bool is_moving() const { return motion.has_value(); }
};

struct TerrainRegion {
  uint8_t class_id = 0;
  Polygon polygon;  // CCW.
};

struct EpisodeSpec {
  int pairs = 20;
  // Trials of each pair; more than one perturbs each (engine/perturbation.h).
  int repeats = 1;
  uint64_t seed = 1;
  double min_distance = 8.0;
  double max_distance = 25.0;
  double clearance = 0.6;  // Of start and goal from every obstacle.
  double time_limit = 120.0;
  double goal_tolerance = kDefaultGoalTolerance;
  // "stuck": the distance to the goal has not dropped by stuck_progress
  // metres within the last stuck_window seconds.
  double stuck_window = 20.0;
  double stuck_progress = 0.5;
};

// The `barn` extension: the BARN challenge's reference path length, from
// which each episode gets BARN's score (BarnScore()).
struct BarnSpec {
  double reference_length_m = 0.0;
};

// BARN's score of one trial (2024 rule): success * OT / clip(AT, 2 OT, 8 OT)
// with the optimal time OT = reference length / 2 m/s (the Jackal's top
// speed) and AT the episode's time, s.
inline constexpr double kBarnTopSpeed = 2.0;  // m/s, the Jackal's.
double BarnScore(double reference_length_m, bool success, double time_s);

// A class name at `node` as its id among the built-in classes and the
// scenario's declared ones; an unknown name fails naming the known.
// (Suite-level specs, such as segmentation models, know the built-in ones.)
uint8_t ReadClassId(const JsonNode& node, const ClassSet& classes = ClassSet());

struct StartGoal {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // x, y, yaw.
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
};

struct Scenario {
  std::string file;  // Where it was read from ("" if built in code).
  std::string name;
  std::string description;
  Eigen::Vector2d arena_size{kDefaultArenaWidth, kDefaultArenaHeight};
  bool walls = true;
  double wall_height = 1.5;
  double wall_thickness = 0.5;
  ClassSet classes;          // The built-in classes and the declared ones.
  uint8_t ground_class = 1;  // kDefaultGroundClass, grass (a test checks)
  std::vector<TerrainRegion> regions;
  NavigableTable navigable{};
  std::vector<std::string> navigable_names;
  std::vector<Obstacle> obstacles;  // Explicit, then generated.
  EpisodeSpec episodes;
  std::vector<StartGoal> pairs;  // Explicit pairs; empty = generate.
  RobotSpec robot;
  CameraSpec camera;
  LaserSpec laser;
  std::optional<BarnSpec> barn;
  nlohmann::json source_json;  // The file as read, for provenance.

  bool Contains(const Eigen::Vector2d& p, double margin = 0.0) const;
  // Distance from p to the nearest static obstacle or wall (inf if none).
  double StaticClearance(const Eigen::Vector2d& p) const;
};

// The first static obstacle that the robot's footprint at `pose` (x, y,
// yaw) overlaps, or nullptr; `*outside` tells whether a footprint corner
// leaves the arena.
const Obstacle* FootprintOverlap(const Scenario& scenario,
                                 const Eigen::Vector3d& pose, bool* outside);

// Reads, validates and generates. Throws InputError naming the file, the
// JSON path and the problem.
Scenario LoadScenario(const std::string& file);
// The same from an already-parsed document; `file` is used in messages and
// relative paths.
Scenario ParseScenario(const nlohmann::json& document, const std::string& file);

// Applies a JSON merge patch of overrides (a suite's `overrides`, or the
// command line's) to a scenario document before it is parsed.
nlohmann::json ApplyOverrides(nlohmann::json document,
                              const nlohmann::json& overrides);

}  // namespace povbench
