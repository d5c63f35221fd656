#include "common/scenario_geometry.h"

#include <utility>

namespace povbench {

namespace {

using nlohmann::json;

json PointJson(const Eigen::Vector2d& p) {
  return json{p.x(), p.y()};
}

json PointsJson(const PointList& points) {
  json out = json::array();
  for (const Eigen::Vector2d& p : points) {
    out.push_back(PointJson(p));
  }
  return out;
}

Eigen::Vector2d PointFrom(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>()};
}

PointList PointsFrom(const json& j) {
  PointList out;
  for (const json& p : j) {
    out.push_back(PointFrom(p));
  }
  return out;
}

json DrawingJson(const ShapeDrawing& d) {
  json discs = json::array();
  for (const Disc& c : d.discs) {
    discs.push_back({c.center.x(), c.center.y(), c.radius});
  }
  json polygons = json::array();
  for (const PointList& p : d.polygons) {
    polygons.push_back(PointsJson(p));
  }
  return {{"discs", discs}, {"polygons", polygons}};
}

ShapeDrawing DrawingFrom(const json& j) {
  ShapeDrawing d;
  for (const json& c : j.value("discs", json::array())) {
    d.discs.push_back({PointFrom(c), c.at(2).get<double>()});
  }
  for (const json& p : j.value("polygons", json::array())) {
    d.polygons.push_back(PointsFrom(p));
  }
  return d;
}

// Reports before `draw` hold two kinds only, circles and polygons; this
// list is closed, so new kinds never need a case here.
ShapeDrawing LegacyDrawing(const ShapeGeometry& s) {
  ShapeDrawing d;
  if (s.center && s.radius) {
    d.discs.push_back({*s.center, *s.radius});
  } else if (s.points) {
    d.polygons.push_back(*s.points);
  }
  return d;
}

json ObstacleJson(const ObstacleGeometry& o) {
  json j = {{"class", o.class_name},
            {"height", o.height},
            {"shape", o.shape.shape},
            {"draw", DrawingJson(o.shape.draw)},
            {"reference", PointJson(o.reference)}};
  if (o.shape.center)
    j["center"] = PointJson(*o.shape.center);
  if (o.shape.radius)
    j["radius"] = *o.shape.radius;
  if (o.shape.points)
    j["points"] = PointsJson(*o.shape.points);
  if (o.waypoints)
    j["waypoints"] = PointsJson(*o.waypoints);
  return j;
}

ObstacleGeometry ObstacleFrom(const json& j) {
  ObstacleGeometry o;
  o.class_name = j.value("class", "");
  o.height = j.value("height", o.height);
  ShapeGeometry& s = o.shape;
  s.shape = j.value("shape", "");
  if (j.contains("center"))
    s.center = PointFrom(j["center"]);
  if (j.contains("radius"))
    s.radius = j["radius"].get<double>();
  if (j.contains("points"))
    s.points = PointsFrom(j["points"]);
  s.draw = j.contains("draw") ? DrawingFrom(j["draw"]) : LegacyDrawing(s);
  if (j.contains("reference")) {
    o.reference = PointFrom(j["reference"]);
  } else if (s.center) {
    o.reference = *s.center;
  } else if (s.points && !s.points->empty()) {
    o.reference = s.points->front();  // What older pages drew from.
  }
  if (j.contains("waypoints"))
    o.waypoints = PointsFrom(j["waypoints"]);
  return o;
}

json PairJson(const PairGeometry& p) {
  return {{"pair", p.pair},
          {"start", {p.start.x(), p.start.y(), p.start.z()}},
          {"goal", PointJson(p.goal)},
          {"optimal_length_m", p.optimal_length_m}};
}

PairGeometry PairFrom(const json& j) {
  PairGeometry p;
  p.pair = j.value("pair", 0);
  if (j.contains("start")) {
    const json& s = j["start"];
    p.start = {s.at(0).get<double>(), s.at(1).get<double>(),
               s.size() > 2 ? s[2].get<double>() : 0.0};
  }
  if (j.contains("goal"))
    p.goal = PointFrom(j["goal"]);
  p.optimal_length_m = j.value("optimal_length_m", 0.0);
  return p;
}

}  // namespace

nlohmann::json ScenarioGeometryJson(const ScenarioGeometry& g) {
  json regions = json::array();
  for (const RegionGeometry& r : g.regions) {
    regions.push_back(
        {{"class", r.class_name}, {"polygon", PointsJson(r.polygon)}});
  }
  json obstacles = json::array();
  for (const ObstacleGeometry& o : g.obstacles) {
    obstacles.push_back(ObstacleJson(o));
  }
  json pairs = json::array();
  for (const PairGeometry& p : g.pairs) {
    pairs.push_back(PairJson(p));
  }
  return {{"arena", PointJson(g.arena)},
          {"walls", g.walls},
          {"ground", g.ground},
          {"navigable", g.navigable},
          {"goal_tolerance", g.goal_tolerance},
          {"regions", regions},
          {"obstacles", obstacles},
          {"pairs", pairs}};
}

ScenarioGeometry ScenarioGeometryFromJson(const nlohmann::json& j) {
  ScenarioGeometry g;
  if (j.contains("arena"))
    g.arena = PointFrom(j["arena"]);
  g.walls = j.value("walls", g.walls);
  g.ground = j.value("ground", g.ground);
  g.navigable = j.value("navigable", g.navigable);
  g.goal_tolerance = j.value("goal_tolerance", g.goal_tolerance);
  for (const json& r : j.value("regions", json::array())) {
    g.regions.push_back(
        {r.value("class", ""), PointsFrom(r.value("polygon", json::array()))});
  }
  for (const json& o : j.value("obstacles", json::array())) {
    g.obstacles.push_back(ObstacleFrom(o));
  }
  for (const json& p : j.value("pairs", json::array())) {
    g.pairs.push_back(PairFrom(p));
  }
  return g;
}

}  // namespace povbench
