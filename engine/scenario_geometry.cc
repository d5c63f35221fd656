#include "engine/scenario_geometry.h"

#include <string>

#include "world/scenario/semantic_classes.h"

namespace povbench {

nlohmann::json ScenarioGeometry(const Scenario& s,
                                const std::vector<EpisodePair>& pairs) {
  auto point = [](const Eigen::Vector2d& p) {
    return nlohmann::json{p.x(), p.y()};
  };
  nlohmann::json obstacles = nlohmann::json::array();
  for (const Obstacle& o : s.obstacles) {
    nlohmann::json j = {{"class", s.classes.Name(o.class_id)},
                        {"height", o.height}};
    if (o.shape.is_circle()) {
      j["shape"] = "circle";
      j["center"] = point(o.shape.center());
      j["radius"] = o.shape.radius();
    } else {
      j["shape"] = "polygon";
      j["points"] = nlohmann::json::array();
      for (const Eigen::Vector2d& p : o.shape.outline())
        j["points"].push_back(point(p));
    }
    if (o.is_moving()) {
      j["waypoints"] = nlohmann::json::array();
      for (const Eigen::Vector2d& p : o.motion->waypoints)
        j["waypoints"].push_back(point(p));
    }
    obstacles.push_back(std::move(j));
  }
  nlohmann::json regions = nlohmann::json::array();
  for (const TerrainRegion& r : s.regions) {
    nlohmann::json poly = nlohmann::json::array();
    for (const Eigen::Vector2d& p : r.polygon)
      poly.push_back(point(p));
    regions.push_back(
        {{"class", s.classes.Name(r.class_id)}, {"polygon", poly}});
  }
  nlohmann::json pair_list = nlohmann::json::array();
  for (const EpisodePair& p : pairs) {
    pair_list.push_back({{"pair", p.index},
                         {"start", {p.start.x(), p.start.y(), p.start.z()}},
                         {"goal", point(p.goal)},
                         {"optimal_length_m", p.optimal_length}});
  }
  return {{"arena", point(s.arena_size)},
          {"walls", s.walls},
          {"ground", s.classes.Name(s.ground_class)},
          {"navigable", s.navigable_names},
          {"goal_tolerance", s.episodes.goal_tolerance},
          {"regions", regions},
          {"obstacles", obstacles},
          {"pairs", pair_list}};
}

}  // namespace povbench
