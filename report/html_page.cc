#include "report/html_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/fixed_text.h"
#include "common/palette.h"
#include "common/scenario_geometry.h"
#include "report/page_assets.h"
#include "report/table.h"
#include "report/table_writer.h"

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
  if (!e.trajectory.empty()) {
    nlohmann::json tr = nlohmann::json::array();
    for (const TrajectorySample& s : e.trajectory) {
      tr.push_back({Milli(s.t), Milli(s.x), Milli(s.y), Milli(s.yaw)});
    }
    j["tr"] = std::move(tr);
  }
  return j;
}

// The page's data: scenarios (first report that has one wins) and every
// episode of the combined report.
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
  return {{"scenarios", scenarios},
          {"episodes", episodes},
          {"palette", PagePalette()}};
}

// The HTML table writer's escape, the one of the format.
std::string Escape(const std::string& s) {
  return HtmlEscape(s);
}

// The i-th planner's bars, in its track colour (common/palette.h).
std::string PlannerColour(size_t i) {
  return HexColour(TrackRgb(i));
}

// Grouped bars of one summary value per scenario and planner, as SVG.
std::string BarChart(const Report& report, const std::string& title,
                     double (*value)(const SummaryRow&)) {
  const std::vector<std::string> scenarios =
      SummaryOrder(report, &SummaryRow::scenario);
  const std::vector<std::string> planners =
      SummaryOrder(report, &SummaryRow::planner);
  const double bar = 14, gap = 18, height = 160, left = 40, top = 28;
  const double group = bar * planners.size() + gap;
  const double width = left + group * scenarios.size() + 10;
  std::ostringstream svg;
  svg << "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
      << "\" height=\"" << top + height + 70 << "\" role=\"img\">"
      << "<text x=\"" << left << "\" y=\"16\" font-weight=\"bold\">"
      << Escape(title) << "</text>";
  for (int tick = 0; tick <= 4; ++tick) {
    const double y = top + height * (1.0 - tick / 4.0);
    svg << "<line x1=\"" << left << "\" x2=\"" << width << "\" y1=\"" << y
        << "\" y2=\"" << y << "\" stroke=\"#ddd\"/><text x=\"" << left - 4
        << "\" y=\"" << y + 4 << "\" text-anchor=\"end\" font-size=\"10\">"
        << Fixed(tick / 4.0, 2) << "</text>";
  }
  for (const SummaryRow& s : report.summary) {
    const size_t g = std::find(scenarios.begin(), scenarios.end(), s.scenario) -
                     scenarios.begin();
    const size_t p = std::find(planners.begin(), planners.end(), s.planner) -
                     planners.begin();
    const double v = std::clamp(value(s), 0.0, 1.0);
    const double x = left + g * group + gap / 2 + p * bar;
    svg << "<rect x=\"" << x << "\" y=\"" << top + height * (1 - v)
        << "\" width=\"" << bar - 2 << "\" height=\"" << height * v
        << "\" fill=\"" << PlannerColour(p) << "\"><title>"
        << Escape(s.scenario + " " + s.planner + ": " + Fixed(v, 3))
        << "</title></rect>";
  }
  for (size_t g = 0; g < scenarios.size(); ++g) {
    svg << "<text x=\"" << left + g * group + group / 2 << "\" y=\""
        << top + height + 14 << "\" text-anchor=\"middle\" font-size=\"11\">"
        << Escape(scenarios[g]) << "</text>";
  }
  double lx = left;
  for (size_t p = 0; p < planners.size(); ++p) {
    svg << "<rect x=\"" << lx << "\" y=\"" << top + height + 30
        << "\" width=\"10\" height=\"10\" fill=\"" << PlannerColour(p)
        << "\"/><text x=\"" << lx + 14 << "\" y=\"" << top + height + 39
        << "\" font-size=\"11\">" << Escape(planners[p]) << "</text>";
    lx += 24 + 7 * planners[p].size();
  }
  svg << "</svg></figure>\n";
  return svg.str();
}

}  // namespace

std::string HtmlResultsPage(const std::vector<Report>& reports,
                            const std::vector<std::string>& labels) {
  const Report combined =
      reports.size() == 1 ? reports[0] : CombineReports(reports, labels);
  std::string names;
  for (const std::string& l : labels) {
    names += (names.empty() ? "" : ", ") + l;
  }
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       << "<title>povbench results: " << Escape(names) << "</title><style>"
       << kPageStyle
       << "</style></head><body>\n<h1>povbench results: " << Escape(names)
       << "</h1>\n<p>" << combined.episodes.size()
       << " episodes; made by povbench "
       << Escape(combined.context.value("povbench_version", "?")) << ", commit "
       << Escape(combined.context.value("git_commit", "?"))
       << ". Click a column to sort it; click an episode to see its map.</p>\n"
       << "<h2>Comparison</h2>\n"
       << FormatTables(combined, TableFormat::kHtml) << "<h2>Figures</h2>\n"
       << BarChart(combined, "Success rate",
                   [](const SummaryRow& s) { return s.success_rate; })
       << BarChart(combined, "SPL",
                   [](const SummaryRow& s) { return s.Metric("spl"); })
       << "<h2>Episodes</h2>\n<p>Failures first. Click one to open its map "
          "with every planner's trajectory on that pair, and replay it.</p>\n"
       << "<div class=\"layout\"><div class=\"scroll\"><table id=\"episodes\" "
          "class=\"sortable\"><thead><tr><th>Scenario</th><th>Pair</th>"
          "<th>Trial</th><th>Planner</th><th>Outcome</th><th>Time s</th>"
          "<th>Path m</th><th>SPL</th><th>Why it ended</th></tr></thead>"
          "<tbody></tbody></table></div><div id=\"map\"></div></div>\n"
       << "<script type=\"application/json\" id=\"data\">";
  // "</" cannot end the data block early: JSON may write it as "<\/".
  std::string data = PageData(reports, combined).dump();
  for (size_t at = 0; (at = data.find("</", at)) != std::string::npos;) {
    data.replace(at, 2, "<\\/");
  }
  page << data << "</script>\n<script>" << kPageScript
       << "</script>\n</body></html>\n";
  return page.str();
}

}  // namespace povbench
