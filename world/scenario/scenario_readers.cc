#include "world/scenario/scenario_readers.h"

#include <algorithm>
#include <map>
#include <vector>

#include "common/fixed_text.h"
#include "world/scenario/poisson_disk.h"

namespace povbench {

using Eigen::Vector2d;

double Positive(const JsonNode& node) {
  const double x = node.Number();
  if (!(x > 0.0)) {
    node.Fail("must be > 0 (got " + Rounded(x) + ")");
  }
  return x;
}

double NonNegative(const JsonNode& node) {
  const double x = node.Number();
  if (x < 0.0) {
    node.Fail("must be >= 0 (got " + Rounded(x) + ")");
  }
  return x;
}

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
    node.Fail("must be > 0 (got " + Rounded(r.x()) + ")");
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
                Rounded(s.arena_size.x()) + "] x [0, " +
                Rounded(s.arena_size.y()) + "] at (" + Rounded(p.x()) + ", " +
                Rounded(p.y()) + ")");
    }
  }
}

namespace {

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

// The keys that describe one shape; a key of another shape on it (a
// `radius` on a box) is an error naming its JSON path, not silently
// ignored. Unknown shapes are left to the caller's message.
void ExpectShapeKeys(const JsonNode& node, const std::string& shape) {
  static const std::map<std::string, std::vector<std::string>> kKeys = {
      {"circle", {"center", "radius"}},
      {"box", {"center", "size", "yaw"}},
      {"polygon", {"points"}}};
  const auto own = kKeys.find(shape);
  if (own == kKeys.end()) {
    return;
  }
  for (const auto& [other, keys] : kKeys) {
    for (const std::string& key : keys) {
      const bool mine = std::find(own->second.begin(), own->second.end(),
                                  key) != own->second.end();
      if (!mine && node.Has(key)) {
        std::string allowed;
        for (const std::string& k : own->second) {
          allowed += (allowed.empty() ? "" : ", ") + k;
        }
        node.At(key).Fail("does not belong to a " + shape +
                          " (its keys: " + allowed + ")");
      }
    }
  }
}

GeneratedClass ReadGeneratedClass(const JsonNode& node, const Scenario& s) {
  GeneratedClass c;
  c.class_id = ReadClassId(node.At("class"), s.classes);
  const std::string shape = node.StringOr("shape", "circle");
  ExpectShapeKeys(node, shape);
  if (shape == "circle") {
    c.shape = GeneratedShape::kCircle;
    c.radius = PositiveRange(node.At("radius"));
  } else if (shape == "box") {
    c.shape = GeneratedShape::kBox;
    c.box_side = PositiveRange(node.At("size"));
  } else {
    node.At("shape").Fail("generators place \"circle\" or \"box\", not \"" +
                          shape + "\"");
  }
  c.height = PositiveRange(node.At("height"));
  ReadPositive(node, "weight", &c.weight);
  return c;
}

}  // namespace

Obstacle ReadObstacle(const JsonNode& node, const Scenario& s) {
  node.ExpectOnlyKeys({"shape", "center", "radius", "size", "yaw", "points",
                       "height", "class", "motion", "name"});
  Obstacle o;
  o.source = node.path();
  const std::string shape = node.At("shape").String();
  ExpectShapeKeys(node, shape);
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
  o.class_id = ReadClassId(node.At("class"), s.classes);
  ExpectInsideArena(s, node, o.shape.ExtentPoints(), "the obstacle");
  if (node.Has("motion")) {
    o.motion = ReadMotion(node.At("motion"), s);
  }
  return o;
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
      spec.classes.push_back(ReadGeneratedClass(c, s));
    }
    if (spec.classes.empty()) {
      node.At("classes").Fail("needs at least one class");
    }
  } else {
    spec.classes.push_back(ReadGeneratedClass(node, s));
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

}  // namespace povbench
