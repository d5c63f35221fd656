#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "world/import/npy.h"

namespace povbench {

// Gazebo world files (SDF) to scenarios (`povbench.scenario/1`): the static
// cylinders and boxes of a world become circle and box obstacles, and with
// the BARN option the world gets the BARN challenge's start, goal, limits
// and reference length. Only the parser lives here; it makes a JSON
// document, which LoadScenario()/ParseScenario() then validate like any
// other scenario.

struct GazeboImportOptions {
  std::string name;  // Scenario name; empty: the file's stem.
  std::string cylinder_class = "pole";
  std::string box_class = "wall";
  // Free space kept between the arena walls and every obstacle, start and
  // goal, m.
  double margin = 1.0;
  // The BARN protocol's pair, time limit, goal tolerance and top speed.
  bool barn = false;
  // The BARN reference path length (BarnReferenceLength()), m; written as
  // the scenario's `barn.reference_length_m` when set.
  std::optional<double> barn_reference_length_m;
};

struct GazeboImport {
  nlohmann::ordered_json scenario;  // Keys in the order of docs/formats.md.
  int cylinders = 0;
  int boxes = 0;
  // What was left out, by reason ("collision of a non-static link",
  // "sphere collision", "tilted cylinder collision", "<include>", ...),
  // for the importer's message on stderr.
  std::map<std::string, int> skipped;
  // Added to Gazebo (x, y) to give arena coordinates.
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// Reads a world file. Throws InputError naming the file and the place (line
// and element) for a missing or unreadable file, malformed XML, a bad value
// or a world without any static cylinder or box.
GazeboImport ImportGazeboWorld(const std::string& file,
                               const GazeboImportOptions& options);
// The same from the file's text; `file` names it in messages and gives the
// default scenario name.
GazeboImport ImportGazeboWorldText(const std::string& text,
                                   const std::string& file,
                                   const GazeboImportOptions& options);

// The BARN challenge's protocol (Perille et al. 2020; scenarios/barn/
// README.md), in Gazebo coordinates; the top speed is kBarnTopSpeed
// (world/scenario/scenario.h).
inline constexpr double kBarnStartX = -2.25;
inline constexpr double kBarnStartY = 3.0;
inline constexpr double kBarnStartYaw = 1.57;
inline constexpr double kBarnGoalX = -2.25;
inline constexpr double kBarnGoalY = 13.0;
inline constexpr double kBarnGoalTolerance = 1.0;  // m
inline constexpr double kBarnTimeLimit = 100.0;    // s
inline constexpr double kBarnRobotLength = 0.508;  // m, the Jackal's
inline constexpr double kBarnRobotWidth = 0.43;    // footprint.
// The Jackal's base limits (its controller's: 4 rad/s, 20 m/s^2, 25
// rad/s^2; the 2 m/s top speed is kBarnTopSpeed) and BARN's move_base
// controller frequency.
inline constexpr double kJackalOmegaMax = 4.0;    // rad/s
inline constexpr double kJackalAccelMax = 20.0;   // m/s^2
inline constexpr double kJackalAlphaMax = 25.0;   // rad/s^2
inline constexpr double kBarnControlRate = 20.0;  // Hz

// BARN's test protocol (its test.sh): worlds 0, 6, ..., 294, ten trials
// each.
inline constexpr int kBarnWorlds = 300;
inline constexpr int kBarnTestStride = 6;
inline constexpr int kBarnTestRepeats = 10;

// A cell (x, y) of BARN's 30 x 30 obstacle grid in Gazebo coordinates.
Eigen::Vector2d BarnCellToGazebo(int64_t x, int64_t y);

// BARN's reference length of a path of grid cells (an N x 2 array): the
// cells' polyline in metres plus the start-to-first-cell and
// last-cell-to-goal segments. Throws InputError when `path` is not N x 2
// with N >= 1.
double BarnReferenceLength(const NpyArray& path, const std::string& file);

}  // namespace povbench
