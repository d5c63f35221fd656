#include "report/page_data.h"

#include <cmath>

#include "common/palette.h"
#include "common/scenario_geometry.h"
#include "report/trajectory_json.h"

namespace povbench {

namespace {

// Rounded to a millimetre (or a millisecond): what a page needs, and a
// short number in the embedded JSON.
double Milli(double x) {
  return std::round(x * 1000.0) / 1000.0;
}

nlohmann::json Point(const Eigen::Vector2d& p) {
  return {Milli(p.x()), Milli(p.y())};
}

nlohmann::json Points(const PointList& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector2d& p : points) {
    out.push_back(Point(p));
  }
  return out;
}

// An obstacle in the page's compact form: colour, discs [x, y, r] and
// polygons to fill (its kind does not matter), the reference point and
// waypoints of a moving one.
nlohmann::json PageObstacle(const ObstacleGeometry& o,
                            const nlohmann::json& colour) {
  nlohmann::json discs = nlohmann::json::array();
  for (const Disc& d : o.shape.draw.discs) {
    discs.push_back(
        {Milli(d.center.x()), Milli(d.center.y()), Milli(d.radius)});
  }
  nlohmann::json polygons = nlohmann::json::array();
  for (const PointList& p : o.shape.draw.polygons) {
    polygons.push_back(Points(p));
  }
  nlohmann::json j = {{"c", colour}, {"d", discs}, {"p", polygons}};
  if (o.waypoints) {
    j["x"] = Point(o.reference);
    j["w"] = Points(*o.waypoints);
  }
  return j;
}

// A scenario of context.scenarios in the page's compact form; class names
// become colours (context.classes, grey when unknown).
nlohmann::json PageScenario(const ScenarioGeometry& s,
                            const nlohmann::json& colours) {
  const auto colour = [&](const std::string& name) {
    return colours.contains(name) ? colours[name]
                                  : nlohmann::json::array({150, 150, 150});
  };
  nlohmann::json obstacles = nlohmann::json::array();
  for (const ObstacleGeometry& o : s.obstacles) {
    obstacles.push_back(PageObstacle(o, colour(o.class_name)));
  }
  nlohmann::json pairs = nlohmann::json::object();
  for (const PairGeometry& p : s.pairs) {
    pairs[std::to_string(p.pair)] = {
        {Milli(p.start.x()), Milli(p.start.y()), Milli(p.start.z())},
        Point(p.goal)};
  }
  nlohmann::json regions = nlohmann::json::array();
  for (const RegionGeometry& r : s.regions) {
    regions.push_back({{"c", colour(r.class_name)}, {"p", Points(r.polygon)}});
  }
  return {{"arena", Point(s.arena)},    {"tol", s.goal_tolerance},
          {"ground", colour(s.ground)}, {"regions", regions},
          {"obstacles", obstacles},     {"pairs", pairs}};
}

// The one palette (common/palette.h), for the page's script.
nlohmann::json PagePalette() {
  nlohmann::json tracks = nlohmann::json::array();
  for (const Rgb& c : kTrackPalette) {
    tracks.push_back(HexColour(c));
  }
  return {{"tracks", tracks},
          {"start", HexColour(kStartColour)},
          {"goal", HexColour(kGoalColour)},
          {"moving_path", HexColour(kMovingPathColour)}};
}

// The trajectory goes in the report's own compact encoding: a paper
// suite's 500 episodes take 1.8 MB where [t, x, y, yaw] rounded to
// millimetres took 3.3 MB, and the script decodes it in a few lines.
nlohmann::json PageEpisode(const EpisodeResult& e) {
  nlohmann::json j = {{"s", e.scenario},
                      {"p", e.pair},
                      {"k", e.repeat},
                      {"pl", e.planner},
                      {"o", OutcomeName(e.outcome)},
                      {"t", Milli(e.time_s)},
                      {"len", Milli(e.path_length_m)},
                      {"spl", Milli(e.spl)},
                      {"why", e.reason}};
  // Infinite (no obstacle anywhere) has no JSON number: left out.
  if (std::isfinite(e.min_clearance_m)) {
    j["cl"] = Milli(e.min_clearance_m);
  }
  if (!e.trajectory.empty()) {
    j["tr"] = TrajectoryD2Json(e.trajectory);
  }
  return j;
}

}  // namespace

nlohmann::json PageData(const std::vector<Report>& reports,
                        const Report& combined) {
  nlohmann::json scenarios = nlohmann::json::object();
  for (const Report& r : reports) {
    const nlohmann::json colours =
        r.context.value("classes", nlohmann::json::object());
    const nlohmann::json geometry =
        r.context.value("scenarios", nlohmann::json::object());
    for (const auto& [name, s] : geometry.items()) {
      if (!scenarios.contains(name)) {
        scenarios[name] = PageScenario(ScenarioGeometryFromJson(s), colours);
      }
    }
  }
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeResult& e : combined.episodes) {
    episodes.push_back(PageEpisode(e));
  }
  nlohmann::json order = nlohmann::json::array();
  for (const std::string& s :
       ReportOrder(combined, "scenarios", &EpisodeResult::scenario)) {
    order.push_back(s);
  }
  return {{"scenarios", scenarios},
          {"scenario_order", order},
          {"planners", SummaryOrder(combined, &SummaryRow::planner)},
          {"episodes", episodes},
          {"palette", PagePalette()}};
}

}  // namespace povbench
