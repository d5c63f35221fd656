#include "world/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/input_error.h"
#include "common/json_node.h"
#include "world/scenario/poisson_disk.h"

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

uint8_t ReadClassId(const JsonNode& node) {
  const std::string name = node.String();
  const auto id = FindClassId(name);
  if (!id) {
    node.Fail("unknown class \"" + name + "\" (known: " + KnownClassNames() +
              ")");
  }
  return *id;
}

namespace {

double Positive(const JsonNode& node) {
  const double x = node.Number();
  if (!(x > 0.0)) {
    node.Fail("must be > 0 (got " + node.raw().dump() + ")");
  }
  return x;
}

double NonNegative(const JsonNode& node) {
  const double x = node.Number();
  if (x < 0.0) {
    node.Fail("must be >= 0 (got " + node.raw().dump() + ")");
  }
  return x;
}

// Optional keys: `*x` keeps its default unless `key` is present.
void ReadPositive(const JsonNode& node, std::string_view key, double* x) {
  if (node.Has(key)) {
    *x = Positive(node.At(key));
  }
}

void ReadNonNegative(const JsonNode& node, std::string_view key, double* x) {
  if (node.Has(key)) {
    *x = NonNegative(node.At(key));
  }
}

Vector2d PositiveRange(const JsonNode& node) {
  const Vector2d r = node.Range();
  if (!(r.x() > 0.0)) {
    node.Fail("must be > 0 (got " + node.raw().dump() + ")");
  }
  return r;
}

Polygon ReadSimplePolygon(const JsonNode& node) {
  // Checking simplicity is quadratic in the points: keep it bounded.
  if (node.ArraySize() > 1000) {
    node.Fail("a polygon may have at most 1000 points");
  }
  Polygon polygon = node.Points();
  if (polygon.size() < 3) {
    node.Fail("a polygon needs at least 3 points");
  }
  if (!IsSimplePolygon(polygon)) {
    node.Fail("polygon self-intersects or is degenerate");
  }
  return CounterClockwise(std::move(polygon));
}

void ExpectInsideArena(const Scenario& s, const JsonNode& node,
                       const Polygon& points, const std::string& what) {
  for (const Vector2d& p : points) {
    if (!s.Contains(p, -1e-9)) {
      node.Fail(what + " reaches outside the arena [0, " +
                std::to_string(s.arena_size.x()) + "] x [0, " +
                std::to_string(s.arena_size.y()) + "] at (" +
                std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
    }
  }
}

Motion ReadMotion(const JsonNode& node, const Scenario& s) {
  node.ExpectOnlyKeys({"waypoints", "speed", "loop"});
  Motion m;
  const JsonNode waypoints = node.At("waypoints");
  m.waypoints = waypoints.Points();
  if (m.waypoints.empty()) {
    waypoints.Fail("needs at least one waypoint");
  }
  ExpectInsideArena(s, waypoints, m.waypoints, "a waypoint");
  m.speed = Positive(node.At("speed"));
  m.loop = node.BoolOr("loop", true);
  return m;
}

Obstacle ReadObstacle(const JsonNode& node, const Scenario& s) {
  node.ExpectOnlyKeys({"shape", "center", "radius", "size", "yaw", "points",
                       "height", "class", "motion", "name"});
  Obstacle o;
  o.source = node.path();
  const std::string shape = node.At("shape").String();
  if (shape == "circle") {
    const Vector2d center = node.At("center").Vec2();
    o.shape = Shape::MakeCircle(center, Positive(node.At("radius")));
  } else if (shape == "box") {
    const Vector2d center = node.At("center").Vec2();
    const JsonNode size = node.At("size");
    const Vector2d sides = size.Vec2();
    if (!(sides.x() > 0.0 && sides.y() > 0.0)) {
      size.Fail("box sides must be > 0");
    }
    o.shape = Shape::MakeBox(center, sides, node.NumberOr("yaw", 0.0));
  } else if (shape == "polygon") {
    o.shape = Shape::MakePolygon(ReadSimplePolygon(node.At("points")));
  } else {
    node.At("shape").Fail("unknown shape \"" + shape +
                          "\" (known: circle, box, polygon)");
  }
  o.height = Positive(node.At("height"));
  o.class_id = ReadClassId(node.At("class"));
  ExpectInsideArena(s, node, o.shape.ExtentPoints(), "the obstacle");
  if (node.Has("motion")) {
    o.motion = ReadMotion(node.At("motion"), s);
  }
  return o;
}

GeneratedClass ReadGeneratedClass(const JsonNode& node) {
  GeneratedClass c;
  c.class_id = ReadClassId(node.At("class"));
  const std::string shape = node.StringOr("shape", "circle");
  if (shape == "circle") {
    c.shape = ShapeKind::kCircle;
    c.radius = PositiveRange(node.At("radius"));
  } else if (shape == "box") {
    c.shape = ShapeKind::kBox;
    c.box_side = PositiveRange(node.At("size"));
  } else {
    node.At("shape").Fail("generators place \"circle\" or \"box\", not \"" +
                          shape + "\"");
  }
  c.height = PositiveRange(node.At("height"));
  ReadPositive(node, "weight", &c.weight);
  return c;
}

std::vector<Obstacle> RunGenerator(const JsonNode& node, const Scenario& s) {
  node.ExpectOnlyKeys({"kind", "seed", "region", "min_gap", "shape", "radius",
                       "size", "height", "class", "classes", "attempts",
                       "fill_darts", "max_count"});
  const JsonNode kind = node.At("kind");
  if (kind.String() != "poisson_disk") {
    kind.Fail("unknown generator \"" + kind.String() +
              "\" (known: poisson_disk)");
  }
  PoissonDiskSpec spec;
  const JsonNode seed = node.At("seed");
  if (seed.Int() < 0) {
    seed.Fail("must be >= 0");
  }
  spec.seed = static_cast<uint64_t>(seed.Int());
  const JsonNode region = node.At("region");
  if (region.ArraySize() != 2) {
    region.Fail("expected [[x0, y0], [x1, y1]]");
  }
  spec.region_min = region.At(size_t{0}).Vec2();
  spec.region_max = region.At(size_t{1}).Vec2();
  if (!(spec.region_min.array() < spec.region_max.array()).all()) {
    region.Fail("needs x0 < x1 and y0 < y1");
  }
  ExpectInsideArena(s, region, {spec.region_min, spec.region_max},
                    "the region");
  spec.min_gap = NonNegative(node.At("min_gap"));
  if (node.Has("classes")) {
    for (const JsonNode& c : node.At("classes").Elements()) {
      c.ExpectOnlyKeys(
          {"class", "shape", "radius", "size", "height", "weight"});
      spec.classes.push_back(ReadGeneratedClass(c));
    }
    if (spec.classes.empty()) {
      node.At("classes").Fail("needs at least one class");
    }
  } else {
    spec.classes.push_back(ReadGeneratedClass(node));
  }
  spec.attempts = node.IntOr("attempts", spec.attempts);
  spec.fill_darts = node.IntOr("fill_darts", spec.fill_darts);
  spec.max_count = node.IntOr("max_count", spec.max_count);
  // Bounded, so that no scenario file can make loading run for hours.
  if (spec.attempts < 1 || spec.attempts > 1000 || spec.fill_darts < 0 ||
      spec.fill_darts > 1000000 || spec.max_count < 0 ||
      spec.max_count > 100000) {
    node.Fail(
        "attempts must be in [1, 1000], fill_darts in [0, 1000000] and "
        "max_count in [0, 100000]");
  }
  return GeneratePoissonDisk(spec, s.obstacles);
}

void ReadEpisodes(const JsonNode& node, EpisodeSpec* e) {
  node.ExpectOnlyKeys({"pairs", "seed", "min_distance", "max_distance",
                       "clearance", "time_limit", "goal_tolerance",
                       "stuck_window", "stuck_progress"});
  if (node.Has("pairs")) {
    e->pairs = node.At("pairs").Int();
    if (e->pairs < 1) {
      node.At("pairs").Fail("must be >= 1");
    }
  }
  if (node.Has("seed")) {
    const int seed = node.At("seed").Int();
    if (seed < 0) {
      node.At("seed").Fail("must be >= 0");
    }
    e->seed = static_cast<uint64_t>(seed);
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
                       "pairs", "robot", "camera", "barn"});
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

  const JsonNode arena = root.At("arena");
  arena.ExpectOnlyKeys({"size", "walls", "wall_height", "wall_thickness"});
  const JsonNode size = arena.At("size");
  s.arena_size = size.Vec2();
  if (!(s.arena_size.x() > 0.0 && s.arena_size.y() > 0.0)) {
    size.Fail("arena sides must be > 0");
  }
  s.walls = arena.BoolOr("walls", true);
  ReadPositive(arena, "wall_height", &s.wall_height);
  ReadPositive(arena, "wall_thickness", &s.wall_thickness);

  if (root.Has("robot"))
    ReadRobot(root.At("robot"), &s.robot);
  if (root.Has("camera"))
    ReadCamera(root.At("camera"), &s.camera);

  if (root.Has("ground")) {
    const JsonNode ground = root.At("ground");
    ground.ExpectOnlyKeys({"class", "regions"});
    if (ground.Has("class")) {
      s.ground_class = ReadClassId(ground.At("class"));
    }
    if (ground.Has("regions")) {
      for (const JsonNode& r : ground.At("regions").Elements()) {
        r.ExpectOnlyKeys({"class", "polygon", "name"});
        TerrainRegion region;
        region.class_id = ReadClassId(r.At("class"));
        region.polygon = ReadSimplePolygon(r.At("polygon"));
        ExpectInsideArena(s, r.At("polygon"), region.polygon, "the region");
        s.regions.push_back(std::move(region));
      }
    }
  }

  if (root.Has("navigable")) {
    const JsonNode navigable = root.At("navigable");
    for (const JsonNode& n : navigable.Elements()) {
      const uint8_t id = ReadClassId(n);
      if (id == kSkyClass) {
        n.Fail("sky can never be navigable");
      }
      s.navigable[id] = true;
      s.navigable_names.push_back(n.String());
    }
  } else {
    // Default: the ground and every terrain class are navigable.
    s.navigable[s.ground_class] = true;
    s.navigable_names.emplace_back(ClassById(s.ground_class).name);
    for (const TerrainRegion& r : s.regions) {
      if (!s.navigable[r.class_id]) {
        s.navigable[r.class_id] = true;
        s.navigable_names.emplace_back(ClassById(r.class_id).name);
      }
    }
  }

  if (root.Has("obstacles")) {
    for (const JsonNode& o : root.At("obstacles").Elements()) {
      s.obstacles.push_back(ReadObstacle(o, s));
    }
  }
  if (root.Has("generate")) {
    const std::vector<JsonNode> generators = root.At("generate").Elements();
    for (size_t g = 0; g < generators.size(); ++g) {
      std::vector<Obstacle> made = RunGenerator(generators[g], s);
      for (size_t i = 0; i < made.size(); ++i) {
        made[i].source = generators[g].path() + "#" + std::to_string(i);
        s.obstacles.push_back(std::move(made[i]));
      }
    }
  }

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
