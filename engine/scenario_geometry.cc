#include "engine/scenario_geometry.h"

#include <string>

#include "common/scenario_geometry.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {

namespace {

// Every obstacle as its shape describes itself (Shape::Geometry), so this
// file never tells kinds apart.
ObstacleGeometry ObstacleOf(const Scenario& s, const Obstacle& o) {
  ObstacleGeometry g;
  g.class_name = s.classes.Name(o.class_id);
  g.height = o.height;
  g.shape = o.shape.Geometry();
  g.reference = o.shape.center();
  if (o.is_moving()) {
    g.waypoints = o.motion->waypoints;
  }
  return g;
}

}  // namespace

nlohmann::json ScenarioGeometryJsonOf(const Scenario& s,
                                      const std::vector<EpisodePair>& pairs) {
  ScenarioGeometry g;
  g.arena = s.arena_size;
  g.walls = s.walls;
  g.ground = s.classes.Name(s.ground_class);
  g.navigable = s.navigable_names;
  g.goal_tolerance = s.episodes.goal_tolerance;
  for (const TerrainRegion& r : s.regions) {
    g.regions.push_back({s.classes.Name(r.class_id), r.polygon});
  }
  for (const Obstacle& o : s.obstacles) {
    g.obstacles.push_back(ObstacleOf(s, o));
  }
  for (const EpisodePair& p : pairs) {
    g.pairs.push_back({p.index, p.start, p.goal, p.optimal_length});
  }
  return ScenarioGeometryJson(g);
}

}  // namespace povbench
