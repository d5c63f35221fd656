#include "world/import/gazebo_import.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <limits>
#include <sstream>

#include <pugixml.hpp>

#include "common/input_error.h"
#include "common/read_file.h"
#include "world/geometry/geometry.h"
#include "world/import/sdf_reader.h"
#include "world/scenario/scenario.h"

namespace povbench {

using Eigen::Vector2d;

namespace {

// Points standing for an obstacle's extent, for the arena's bounds.
std::vector<Vector2d> ExtentPoints(const ImportedObstacle& o) {
  if (!o.is_cylinder) {
    return BoxCorners(o.center, o.size, o.yaw);
  }
  return {o.center - Vector2d(o.radius, o.radius),
          o.center + Vector2d(o.radius, o.radius)};
}

nlohmann::ordered_json Point(const Vector2d& p) {
  return {Round6(p.x()), Round6(p.y())};
}

// The static cylinders and boxes of the one <world> of an SDF text, and
// what was skipped.
std::vector<ImportedObstacle> ReadSdfObstacles(
    const std::string& text, const std::string& file,
    std::map<std::string, int>* skipped) {
  SdfReader reader(text, file);
  pugi::xml_document document;
  const pugi::xml_parse_result parsed =
      document.load_buffer(text.data(), text.size());
  if (!parsed) {
    throw InputError(file, reader.Position(parsed.offset),
                     std::string("malformed XML: ") + parsed.description());
  }
  const pugi::xml_node sdf = document.document_element();
  if (std::strcmp(sdf.name(), "sdf") != 0) {
    throw InputError(file, reader.Place(sdf),
                     "the root element is <" + std::string(sdf.name()) +
                         ">, expected <sdf>");
  }
  const auto worlds = sdf.children("world");
  const auto world_count = std::distance(worlds.begin(), worlds.end());
  if (world_count != 1) {
    throw InputError(
        file, reader.Place(sdf),
        "expected one <world>, found " + std::to_string(world_count));
  }
  reader.ReadWorld(sdf.child("world"));
  std::vector<ImportedObstacle> obstacles = reader.obstacles();
  if (obstacles.empty()) {
    throw InputError(file, reader.Place(sdf.child("world")),
                     "the world has no static cylinder or box to import");
  }

  *skipped = reader.skipped();
  return obstacles;
}

// Counts the obstacles and sets the offset into the arena; returns the
// arena's size.
Vector2d PlaceInArena(const std::vector<ImportedObstacle>& obstacles,
                      const GazeboImportOptions& options, GazeboImport* out) {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d hi = -lo;
  auto include = [&](const Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const ImportedObstacle& o : obstacles) {
    for (const Vector2d& p : ExtentPoints(o)) {
      include(p);
    }
    (o.is_cylinder ? out->cylinders : out->boxes) += 1;
  }
  const Vector2d start(kBarnStartX, kBarnStartY);
  const Vector2d goal(kBarnGoalX, kBarnGoalY);
  if (options.barn) {
    include(start);
    include(goal);
  }
  // The arena's corner goes `margin` below the lowest extent, rounded to a
  // millimetre so that the offset reads cleanly in the description.
  // The far side is rounded up, by less than a nanometre of slack so that
  // 6.5000000000001 stays 6.5.
  const Vector2d corner =
      ((lo.array() - options.margin) * 1000.0).round() / 1000.0;
  out->offset = -corner;
  const Vector2d size =
      ((hi.array() + options.margin - corner.array()) * 1000.0 - 1e-6).ceil() /
      1000.0;

  return size;
}

std::string Description(const std::string& file,
                        const GazeboImportOptions& options,
                        const GazeboImport& out) {
  std::string description =
      "From " + std::filesystem::path(file).filename().string() +
      " (Gazebo SDF): " + std::to_string(out.cylinders) +
      " static cylinders and " + std::to_string(out.boxes) +
      " static boxes, moved by (" + FormatNumber(out.offset.x()) + ", " +
      FormatNumber(out.offset.y()) + ") m into the arena";
  if (options.barn) {
    description += "; BARN protocol: start (" + FormatNumber(kBarnStartX) +
                   ", " + FormatNumber(kBarnStartY) + ", yaw " +
                   FormatNumber(kBarnStartYaw) + "), goal (" +
                   FormatNumber(kBarnGoalX) + ", " + FormatNumber(kBarnGoalY) +
                   ") in Gazebo coordinates, " +
                   FormatNumber(kBarnGoalTolerance) + " m goal tolerance, " +
                   FormatNumber(kBarnTimeLimit) + " s, " +
                   FormatNumber(kBarnTopSpeed) + " m/s";
  }

  return description;
}

nlohmann::ordered_json ObstacleList(
    const std::vector<ImportedObstacle>& obstacles,
    const GazeboImportOptions& options, const Vector2d& offset) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ImportedObstacle& o : obstacles) {
    const Vector2d center = o.center + offset;
    if (o.is_cylinder) {
      list.push_back({{"shape", "circle"},
                      {"center", Point(center)},
                      {"radius", Round6(o.radius)},
                      {"height", Round6(o.height)},
                      {"class", options.cylinder_class}});
    } else {
      list.push_back({{"shape", "box"},
                      {"center", Point(center)},
                      {"size", Point(o.size)},
                      {"yaw", Round6(o.yaw)},
                      {"height", Round6(o.height)},
                      {"class", options.box_class}});
    }
  }
  return list;
}

// Episodes, pairs and robot: BARN's protocol, or pairs across the arena.
void WriteEpisodes(const GazeboImportOptions& options, const Vector2d& offset,
                   const Vector2d& size, nlohmann::ordered_json* scenario) {
  nlohmann::ordered_json& s = *scenario;
  const Vector2d start(kBarnStartX, kBarnStartY);
  const Vector2d goal(kBarnGoalX, kBarnGoalY);
  if (options.barn) {
    const Vector2d a = start + offset;
    // BARN has no stuck rule: stuck_progress 0 turns povbench's off.
    s["episodes"] = {{"time_limit", kBarnTimeLimit},
                     {"goal_tolerance", kBarnGoalTolerance},
                     {"stuck_progress", 0.0}};
    s["pairs"] = nlohmann::ordered_json::array(
        {{{"start", {Round6(a.x()), Round6(a.y()), kBarnStartYaw}},
          {"goal", Point(goal + offset)}}});
    // The Jackal's limits (its base controller's) and BARN's move_base
    // rate, the same for every planner: they admit BARN's configuration.
    s["robot"] = {{"footprint", {kBarnRobotLength, kBarnRobotWidth}},
                  {"v_max", kBarnTopSpeed},
                  {"omega_max", kJackalOmegaMax},
                  {"a_max", kJackalAccelMax},
                  {"alpha_max", kJackalAlphaMax},
                  {"control_rate", kBarnControlRate}};
  } else {
    // Pairs drawn across the whole arena: the defaults are made for 30 m
    // arenas and may ask for more distance than the world has.
    const double diagonal = size.norm();
    s["episodes"] = {{"pairs", 20},
                     {"seed", 1},
                     {"min_distance", std::round(3.0 * diagonal) / 10.0},
                     {"max_distance", std::ceil(10.0 * diagonal) / 10.0}};
  }
}

}  // namespace

GazeboImport ImportGazeboWorldText(const std::string& text,
                                   const std::string& file,
                                   const GazeboImportOptions& options) {
  GazeboImport out;
  const std::vector<ImportedObstacle> obstacles =
      ReadSdfObstacles(text, file, &out.skipped);
  const Vector2d size = PlaceInArena(obstacles, options, &out);
  const std::string name = options.name.empty()
                               ? std::filesystem::path(file).stem().string()
                               : options.name;
  nlohmann::ordered_json& s = out.scenario;
  s["schema"] = kScenarioSchema;
  s["name"] = name;
  s["description"] = Description(file, options, out);
  s["arena"] = {{"size", Point(size)}, {"walls", true}};
  s["ground"] = {{"class", "floor"}};
  s["navigable"] = {"floor"};
  s["obstacles"] = ObstacleList(obstacles, options, out.offset);
  WriteEpisodes(options, out.offset, size, &s);
  if (options.barn_reference_length_m) {
    s["barn"] = {
        {"reference_length_m", Round6(*options.barn_reference_length_m)}};
  }
  return out;
}

GazeboImport ImportGazeboWorld(const std::string& file,
                               const GazeboImportOptions& options) {
  return ImportGazeboWorldText(ReadRegularFile(file), file, options);
}

Vector2d BarnCellToGazebo(int64_t x, int64_t y) {
  // BARN's cylinders have radius 0.075 m, so cells are 0.15 m apart; the
  // shifts place the grid in the corridor (BARN's
  // path_coord_to_gazebo_coord).
  return {0.15 * static_cast<double>(x) - 4.575,
          0.15 * static_cast<double>(y) + 5.075};
}

double BarnReferenceLength(const NpyArray& path, const std::string& file) {
  if (path.shape.size() != 2 || path.shape[1] != 2 || path.shape[0] < 1) {
    std::string shape;
    for (size_t d : path.shape) {
      shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    }
    throw InputError(
        file, "shape",
        "a BARN path is an N x 2 array of cells (N >= 1), found (" + shape +
            ")");
  }
  Vector2d previous(kBarnStartX, kBarnStartY);
  double length = 0.0;
  for (size_t i = 0; i < path.shape[0]; ++i) {
    const Vector2d p =
        BarnCellToGazebo(path.values[2 * i], path.values[2 * i + 1]);
    length += (p - previous).norm();
    previous = p;
  }
  return length + (Vector2d(kBarnGoalX, kBarnGoalY) - previous).norm();
}

}  // namespace povbench
