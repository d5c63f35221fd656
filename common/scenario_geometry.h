#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace povbench {

// A scenario's geometry as reports hold it (context.scenarios,
// docs/formats.md): written by engine/ from world/'s scenario, read back
// once, typed, by whoever draws it (the HTML page in report/, the maps in
// render/). It lives in common/ because report/ may not include world/.
//
// Readers draw an obstacle from its `draw` (filled discs and polygons in
// its class colour), never from its kind, so a new kind of shape changes
// world/ only; the kind's own keys (`shape`, `center`, `radius`,
// `points`) stay for outside tools.

// What a scenario without these keys is: the scenario format's defaults
// (world/scenario/scenario.h takes its own from here).
inline constexpr double kDefaultArenaWidth = 30.0;    // m
inline constexpr double kDefaultArenaHeight = 30.0;   // m
inline constexpr double kDefaultGoalTolerance = 0.5;  // m
inline constexpr const char* kDefaultGroundClass = "grass";

using PointList = std::vector<Eigen::Vector2d>;

struct Disc {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

// A shape as a reader fills it: the union of these, in one colour.
struct ShapeDrawing {
  std::vector<Disc> discs;
  std::vector<PointList> polygons;  // Simple, counter-clockwise.
};

// An obstacle's shape in a report: its kind as reports have always named
// it (`shape`) with that kind's keys, and the drawing every reader uses.
struct ShapeGeometry {
  std::string shape;
  std::optional<Eigen::Vector2d> center;
  std::optional<double> radius;
  std::optional<PointList> points;
  ShapeDrawing draw;
};

struct ObstacleGeometry {
  std::string class_name;
  double height = 1.0;
  ShapeGeometry shape;
  // The shape's reference point, where a moving obstacle's path starts.
  Eigen::Vector2d reference = Eigen::Vector2d::Zero();
  std::optional<PointList> waypoints;  // Moving obstacles only.
};

struct RegionGeometry {
  std::string class_name;
  PointList polygon;
};

struct PairGeometry {
  int pair = 0;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // x, y, yaw
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double optimal_length_m = 0.0;
};

struct ScenarioGeometry {
  Eigen::Vector2d arena{kDefaultArenaWidth, kDefaultArenaHeight};
  bool walls = true;
  std::string ground = kDefaultGroundClass;
  std::vector<std::string> navigable;
  double goal_tolerance = kDefaultGoalTolerance;
  std::vector<RegionGeometry> regions;
  std::vector<ObstacleGeometry> obstacles;
  std::vector<PairGeometry> pairs;
};

nlohmann::json ScenarioGeometryJson(const ScenarioGeometry& geometry);

// Reads what ScenarioGeometryJson wrote; a missing key takes the default
// above. Reports written before `draw` existed hold circles and polygons
// only, and get their drawing from `center` and `radius` or `points`.
// Throws nlohmann::json::exception on a value of the wrong type.
ScenarioGeometry ScenarioGeometryFromJson(const nlohmann::json& json);

}  // namespace povbench
