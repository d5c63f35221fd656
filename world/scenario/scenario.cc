#include "world/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/input_error.h"
#include "common/json_node.h"
#include "world/scenario/poisson_disk.h"
#include "world/scenario/scenario_readers.h"

namespace povbench {

using Eigen::Vector2d;

bool Scenario::Contains(const Vector2d& p, double margin) const {
  return p.x() >= margin && p.y() >= margin &&
         p.x() <= arena_size.x() - margin && p.y() <= arena_size.y() - margin;
}

double Scenario::StaticClearance(const Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (walls) {
    best = std::min(
        {p.x(), p.y(), arena_size.x() - p.x(), arena_size.y() - p.y()});
    best = std::max(best, 0.0);
  }
  for (const Obstacle& o : obstacles) {
    if (!o.is_moving()) {
      best = std::min(best, o.shape.DistanceTo(p));
    }
  }
  return best;
}

double BarnScore(double reference_length_m, bool success, double time_s) {
  if (!success) {
    return 0.0;
  }
  const double optimal_time = reference_length_m / kBarnTopSpeed;
  return optimal_time /
         std::clamp(time_s, 2.0 * optimal_time, 8.0 * optimal_time);
}

nlohmann::json ApplyOverrides(nlohmann::json document,
                              const nlohmann::json& overrides) {
  if (!overrides.is_null()) {
    document.merge_patch(overrides);
  }
  return document;
}

uint8_t ReadClassId(const JsonNode& node, const ClassSet& classes) {
  const std::string name = node.String();
  const auto id = classes.Find(name);
  if (!id) {
    node.Fail("unknown class \"" + name + "\" (known: " + classes.KnownNames() +
              "; a scenario may declare its own in \"classes\")");
  }
  return *id;
}

namespace {

// `classes`: [{"name", "colour": [r, g, b], "navigable"}], each a name no
// built-in class has, at most 192 of them (ids 64..255).
ClassSet ReadDeclaredClasses(const JsonNode& node) {
  std::vector<DeclaredClass> declared;
  for (const JsonNode& c : node.Elements()) {
    c.ExpectOnlyKeys({"name", "colour", "navigable"});
    DeclaredClass d;
    d.name = c.At("name").String();
    if (d.name.empty()) {
      c.At("name").Fail("must not be empty");
    }
    if (ClassSet(declared).Find(d.name)) {
      c.At("name").Fail("\"" + d.name +
                        "\" is already a class (built-in or declared)");
    }
    if (c.Has("colour")) {
      const JsonNode colour = c.At("colour");
      if (colour.ArraySize() != 3) {
        colour.Fail("expected [r, g, b], each 0..255");
      }
      for (size_t k = 0; k < 3; ++k) {
        const int v = colour.At(k).Int();
        if (v < 0 || v > 255) {
          colour.At(k).Fail("must be within [0, 255]");
        }
        d.rgb[k] = static_cast<uint8_t>(v);
      }
    }
    d.navigable = c.BoolOr("navigable", false);
    declared.push_back(std::move(d));
  }
  if (declared.size() > 256u - kFirstDeclaredClass) {
    node.Fail("at most " + std::to_string(256 - kFirstDeclaredClass) +
              " declared classes");
  }
  return ClassSet(std::move(declared));
}

// More trials than this per pair is a mistake, not a study; likewise more
// pairs (the largest study draws 300) and more episodes of one planner in
// one scenario. Checked here, before a single pair is drawn.
constexpr int kMaxRepeats = 1000;
constexpr int kMaxPairs = 100000;
constexpr int kMaxEpisodesPerPlanner = 1000000;

void ReadEpisodes(const JsonNode& node, EpisodeSpec* e) {
  node.ExpectOnlyKeys({"pairs", "repeats", "seed", "min_distance",
                       "max_distance", "clearance", "time_limit",
                       "goal_tolerance", "stuck_window", "stuck_progress"});
  if (node.Has("pairs")) {
    e->pairs = node.At("pairs").Int();
    if (e->pairs < 1 || e->pairs > kMaxPairs) {
      node.At("pairs").Fail("must be within [1, " + std::to_string(kMaxPairs) +
                            "]");
    }
  }
  if (node.Has("repeats")) {
    e->repeats = node.At("repeats").Int();
    if (e->repeats < 1 || e->repeats > kMaxRepeats) {
      node.At("repeats").Fail("must be within [1, " +
                              std::to_string(kMaxRepeats) + "]");
    }
  }
  if (node.Has("seed")) {
    const int seed = node.At("seed").Int();
    if (seed < 0) {
      node.At("seed").Fail("must be >= 0");
    }
    e->seed = static_cast<uint64_t>(seed);
  }
  if (static_cast<int64_t>(e->pairs) * e->repeats > kMaxEpisodesPerPlanner) {
    node.Fail("pairs x repeats is more than " +
              std::to_string(kMaxEpisodesPerPlanner) + " episodes a planner");
  }
  ReadNonNegative(node, "min_distance", &e->min_distance);
  ReadPositive(node, "max_distance", &e->max_distance);
  ReadNonNegative(node, "clearance", &e->clearance);
  ReadPositive(node, "time_limit", &e->time_limit);
  ReadPositive(node, "goal_tolerance", &e->goal_tolerance);
  ReadPositive(node, "stuck_window", &e->stuck_window);
  ReadNonNegative(node, "stuck_progress", &e->stuck_progress);
  if (e->min_distance > e->max_distance) {
    node.Fail("min_distance exceeds max_distance");
  }
}

void ReadRobot(const JsonNode& node, RobotSpec* r) {
  node.ExpectOnlyKeys({"footprint", "v_max", "omega_max", "a_max", "alpha_max",
                       "physics_rate", "control_rate"});
  if (node.Has("footprint")) {
    const JsonNode f = node.At("footprint");
    r->footprint = f.Vec2();
    if (!(r->footprint.x() > 0.0 && r->footprint.y() > 0.0)) {
      f.Fail("footprint sides must be > 0");
    }
  }
  ReadPositive(node, "v_max", &r->v_max);
  ReadPositive(node, "omega_max", &r->omega_max);
  ReadPositive(node, "a_max", &r->a_max);
  ReadPositive(node, "alpha_max", &r->alpha_max);
  ReadPositive(node, "physics_rate", &r->physics_rate);
  ReadPositive(node, "control_rate", &r->control_rate);
  const double ratio = r->physics_rate / r->control_rate;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9) {
    node.Fail("physics_rate must be a whole multiple of control_rate");
  }
}

void ReadCamera(const JsonNode& node, CameraSpec* c) {
  node.ExpectOnlyKeys({"width", "height", "hfov_deg", "fx", "fy", "cx", "cy",
                       "pitch_deg", "mount_height", "mount_forward",
                       "depth_range"});
  c->width = node.IntOr("width", c->width);
  c->height = node.IntOr("height", c->height);
  c->hfov_deg = node.NumberOr("hfov_deg", c->hfov_deg);
  ReadPositive(node, "fx", &c->fx);
  ReadPositive(node, "fy", &c->fy);
  if (node.Has("cx"))
    c->cx = node.At("cx").Number();
  if (node.Has("cy"))
    c->cy = node.At("cy").Number();
  c->pitch_deg = node.NumberOr("pitch_deg", c->pitch_deg);
  c->mount_height = node.NumberOr("mount_height", c->mount_height);
  c->mount_forward = node.NumberOr("mount_forward", c->mount_forward);
  c->depth_range = node.NumberOr("depth_range", c->depth_range);
  try {
    CameraModel model(*c);
  } catch (const std::invalid_argument& e) {
    node.Fail(std::string("impossible camera: ") + e.what());
  }
}

void ReadLaser(const JsonNode& node, LaserSpec* l) {
  node.ExpectOnlyKeys({"fov_deg", "beams", "range_min", "range_max",
                       "mount_forward", "mount_height", "range_noise",
                       "dropout"});
  ReadPositive(node, "fov_deg", &l->fov_deg);
  if (l->fov_deg > 360.0) {
    node.At("fov_deg").Fail("must be at most 360");
  }
  l->beams = node.IntOr("beams", l->beams);
  if (l->beams < 1 || l->beams > 100000) {
    node.At("beams").Fail("must be in [1, 100000]");
  }
  ReadNonNegative(node, "range_min", &l->range_min);
  ReadPositive(node, "range_max", &l->range_max);
  if (l->range_min >= l->range_max) {
    node.Fail("range_min must be below range_max");
  }
  l->mount_forward = node.NumberOr("mount_forward", l->mount_forward);
  ReadNonNegative(node, "mount_height", &l->mount_height);
  ReadNonNegative(node, "range_noise", &l->range_noise);
  ReadNonNegative(node, "dropout", &l->dropout);
  if (l->dropout > 1.0) {
    node.At("dropout").Fail("must be a probability in [0, 1]");
  }
}

void ExpectFreeStart(const Scenario& s, const JsonNode& node,
                     const Eigen::Vector3d& start) {
  bool outside = false;
  const Obstacle* hit = FootprintOverlap(s, start, &outside);
  if (outside) {
    node.Fail("the robot's footprint at the start leaves the arena");
  }
  if (hit != nullptr) {
    node.Fail("the robot's footprint at the start overlaps the obstacle at " +
              hit->source);
  }
}

void ReadPairs(const JsonNode& node, Scenario* s) {
  for (const JsonNode& p : node.Elements()) {
    p.ExpectOnlyKeys({"start", "goal"});
    StartGoal pair;
    const JsonNode start = p.At("start");
    if (start.ArraySize() != 3) {
      start.Fail("expected [x, y, yaw]");
    }
    pair.start = {start.At(size_t{0}).Number(), start.At(size_t{1}).Number(),
                  start.At(size_t{2}).Number()};
    ExpectFreeStart(*s, start, pair.start);
    const JsonNode goal = p.At("goal");
    pair.goal = goal.Vec2();
    if (!s->Contains(pair.goal)) {
      goal.Fail("the goal is outside the arena");
    }
    if (s->StaticClearance(pair.goal) <= 0.0) {
      goal.Fail("the goal is inside an obstacle");
    }
    s->pairs.push_back(pair);
  }
}

void ReadArena(const JsonNode& arena, Scenario* s) {
  arena.ExpectOnlyKeys({"size", "walls", "wall_height", "wall_thickness"});
  const JsonNode size = arena.At("size");
  s->arena_size = size.Vec2();
  if (!(s->arena_size.x() > 0.0 && s->arena_size.y() > 0.0)) {
    size.Fail("arena sides must be > 0");
  }
  s->walls = arena.BoolOr("walls", true);
  ReadPositive(arena, "wall_height", &s->wall_height);
  ReadPositive(arena, "wall_thickness", &s->wall_thickness);
}

void ReadGround(const JsonNode& ground, Scenario* s) {
  ground.ExpectOnlyKeys({"class", "regions"});
  if (ground.Has("class")) {
    s->ground_class = ReadClassId(ground.At("class"), s->classes);
  }
  if (ground.Has("regions")) {
    for (const JsonNode& r : ground.At("regions").Elements()) {
      r.ExpectOnlyKeys({"class", "polygon", "name"});
      TerrainRegion region;
      region.class_id = ReadClassId(r.At("class"), s->classes);
      region.polygon = ReadSimplePolygon(r.At("polygon"));
      ExpectInsideArena(*s, r.At("polygon"), region.polygon, "the region");
      s->regions.push_back(std::move(region));
    }
  }
}

// The navigable classes: as listed, or the ground, every terrain class and
// the declared classes that say they are navigable.
void ReadNavigable(const JsonNode& root, Scenario* s) {
  if (root.Has("navigable")) {
    const JsonNode navigable = root.At("navigable");
    for (const JsonNode& n : navigable.Elements()) {
      const uint8_t id = ReadClassId(n, s->classes);
      if (id == kSkyClass) {
        n.Fail("sky can never be navigable");
      }
      s->navigable[id] = true;
      s->navigable_names.push_back(n.String());
    }
  } else {
    // Default: the ground and every terrain class are navigable.
    s->navigable[s->ground_class] = true;
    s->navigable_names.push_back(s->classes.Name(s->ground_class));
    for (const TerrainRegion& r : s->regions) {
      if (!s->navigable[r.class_id]) {
        s->navigable[r.class_id] = true;
        s->navigable_names.push_back(s->classes.Name(r.class_id));
      }
    }
    for (const DeclaredClass& d : s->classes.declared()) {
      const uint8_t id = *s->classes.Find(d.name);
      if (d.navigable && !s->navigable[id]) {
        s->navigable[id] = true;
        s->navigable_names.push_back(d.name);
      }
    }
  }
}

// Explicit obstacles, then generated ones, each generator placing its
// own around all before it.
void ReadObstacles(const JsonNode& root, Scenario* s) {
  if (root.Has("obstacles")) {
    for (const JsonNode& o : root.At("obstacles").Elements()) {
      s->obstacles.push_back(ReadObstacle(o, *s));
    }
  }
  if (root.Has("generate")) {
    const std::vector<JsonNode> generators = root.At("generate").Elements();
    for (size_t g = 0; g < generators.size(); ++g) {
      std::vector<Obstacle> made = RunGenerator(generators[g], *s);
      for (size_t i = 0; i < made.size(); ++i) {
        made[i].source = generators[g].path() + "#" + std::to_string(i);
        s->obstacles.push_back(std::move(made[i]));
      }
    }
  }
}

}  // namespace

const Obstacle* FootprintOverlap(const Scenario& s, const Eigen::Vector3d& pose,
                                 bool* outside) {
  const Polygon footprint =
      BoxCorners(pose.head<2>(), s.robot.footprint, pose.z());
  *outside = false;
  for (const Vector2d& corner : footprint) {
    *outside = *outside || !s.Contains(corner);
  }
  for (const Obstacle& o : s.obstacles) {
    if (o.is_moving()) {
      continue;
    }
    const bool overlap = o.shape.Overlaps(footprint);
    if (overlap) {
      return &o;
    }
  }
  return nullptr;
}

Scenario ParseScenario(const nlohmann::json& document,
                       const std::string& file) {
  const JsonNode root(document, file, "");
  root.ExpectOnlyKeys({"schema", "name", "description", "arena", "ground",
                       "navigable", "obstacles", "generate", "episodes",
                       "pairs", "robot", "camera", "laser", "barn", "classes"});
  Scenario s;
  s.file = file;
  s.source_json = document;
  const JsonNode schema = root.At("schema");
  if (schema.String() != kScenarioSchema) {
    schema.Fail("expected \"" + std::string(kScenarioSchema) + "\", found \"" +
                schema.String() + "\"");
  }
  s.name = root.At("name").String();
  if (s.name.empty()) {
    root.At("name").Fail("must not be empty");
  }
  s.description = root.StringOr("description", "");

  if (root.Has("classes")) {
    s.classes = ReadDeclaredClasses(root.At("classes"));
  }
  ReadArena(root.At("arena"), &s);

  if (root.Has("robot"))
    ReadRobot(root.At("robot"), &s.robot);
  if (root.Has("camera"))
    ReadCamera(root.At("camera"), &s.camera);
  if (root.Has("laser"))
    ReadLaser(root.At("laser"), &s.laser);

  if (root.Has("ground")) {
    ReadGround(root.At("ground"), &s);
  }

  ReadNavigable(root, &s);

  ReadObstacles(root, &s);

  if (root.Has("episodes"))
    ReadEpisodes(root.At("episodes"), &s.episodes);
  if (root.Has("pairs"))
    ReadPairs(root.At("pairs"), &s);
  if (root.Has("barn")) {
    const JsonNode barn = root.At("barn");
    barn.ExpectOnlyKeys({"reference_length_m"});
    s.barn = BarnSpec{Positive(barn.At("reference_length_m"))};
  }
  return s;
}

Scenario LoadScenario(const std::string& file) {
  return ParseScenario(ParseJsonFile(file), file);
}

}  // namespace povbench
