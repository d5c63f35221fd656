#include "report/html_page.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/fixed_text.h"
#include "report/table.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

// Rounded to a millimetre (or a millisecond): what a page needs, and a
// short number in the embedded JSON.
double Milli(double x) {
  return std::round(x * 1000.0) / 1000.0;
}

nlohmann::json Point(const nlohmann::json& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : p) {
    out.push_back(Milli(v.get<double>()));
  }
  return out;
}

// A scenario of context.scenarios in the page's compact form; class names
// become colours (context.classes, grey when unknown).
nlohmann::json PageScenario(const nlohmann::json& s,
                            const nlohmann::json& colours) {
  const auto colour = [&](const nlohmann::json& name) {
    const std::string n = name.is_string() ? name.get<std::string>() : "";
    return colours.contains(n) ? colours[n]
                               : nlohmann::json::array({150, 150, 150});
  };
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& o : s.value("obstacles", nlohmann::json::array())) {
    nlohmann::json j = {{"c", colour(o.value("class", nlohmann::json()))}};
    if (o.value("shape", "") == "circle") {
      j["x"] = Point(o["center"]);
      j["r"] = Milli(o["radius"].get<double>());
    } else {
      j["p"] = nlohmann::json::array();
      for (const auto& p : o.value("points", nlohmann::json::array())) {
        j["p"].push_back(Point(p));
      }
    }
    if (o.contains("waypoints")) {
      j["w"] = nlohmann::json::array();
      for (const auto& p : o["waypoints"]) {
        j["w"].push_back(Point(p));
      }
    }
    obstacles.push_back(std::move(j));
  }
  nlohmann::json pairs = nlohmann::json::object();
  for (const auto& p : s.value("pairs", nlohmann::json::array())) {
    pairs[std::to_string(p.value("pair", 0))] = {Point(p["start"]),
                                                 Point(p["goal"])};
  }
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& r : s.value("regions", nlohmann::json::array())) {
    nlohmann::json poly = nlohmann::json::array();
    for (const auto& p : r["polygon"]) {
      poly.push_back(Point(p));
    }
    regions.push_back({{"c", colour(r["class"])}, {"p", poly}});
  }
  return {{"arena", Point(s.value("arena", nlohmann::json::array({30, 30})))},
          {"tol", s.value("goal_tolerance", 0.5)},
          {"ground", colour(s.value("ground", nlohmann::json("grass")))},
          {"regions", regions},
          {"obstacles", obstacles},
          {"pairs", pairs}};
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
        scenarios[name] = PageScenario(s, colours);
      }
    }
  }
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeResult& e : combined.episodes) {
    episodes.push_back(PageEpisode(e));
  }
  return {{"scenarios", scenarios}, {"episodes", episodes}};
}

// The HTML table writer's escape, the one of the format.
std::string Escape(const std::string& s) {
  return HtmlEscape(s);
}

// Okabe-Ito, as the renders' tracks (render/map_render.cc TrackColour).
const char* PlannerColour(size_t i) {
  static const char* kPalette[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                   "#e69f00", "#56b4e9", "#f0e442"};
  return kPalette[i % 7];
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

// The page's script: sortable tables, the episode list, the map with its
// replay slider. Plain JavaScript, no library.
constexpr const char* kScript = R"JS(
"use strict";
const DATA = JSON.parse(document.getElementById("data").textContent);
const SVGNS = "http://www.w3.org/2000/svg";
const PALETTE = ["#0072b2","#d55e00","#009e73","#cc79a7","#e69f00","#56b4e9","#f0e442"];
const planners = [...new Set(DATA.episodes.map(e => e.pl))];
const colourOf = pl => PALETTE[planners.indexOf(pl) % PALETTE.length];
const rgb = c => "rgb(" + c.join(",") + ")";

function sortTable(table, col) {
  const body = table.tBodies[0];
  const asc = table.dataset.sortCol == col ? table.dataset.sortDir != "asc" : true;
  table.dataset.sortCol = col; table.dataset.sortDir = asc ? "asc" : "desc";
  const key = tr => {
    const t = tr.cells[col].textContent.trim();
    const n = parseFloat(t.replace(/^[<]/, ""));
    return isNaN(n) ? t : n;
  };
  const rows = [...body.rows].sort((a, b) => {
    const x = key(a), y = key(b);
    const c = (typeof x == "number" && typeof y == "number") ? x - y
              : String(x).localeCompare(String(y));
    return asc ? c : -c;
  });
  rows.forEach(r => body.appendChild(r));
}
document.querySelectorAll("table.sortable").forEach(table => {
  [...table.tHead.rows[0].cells].forEach((th, i) => {
    th.title = "sort"; th.addEventListener("click", () => sortTable(table, i));
  });
});

function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}

// The map of a scenario's pair with the trajectories of its episodes.
function showPair(scenario, pair, repeat, chosen) {
  const panel = document.getElementById("map");
  panel.innerHTML = "";
  const s = DATA.scenarios[scenario];
  const eps = DATA.episodes.filter(e => e.s == scenario && e.p == pair && e.k == repeat);
  const h = document.createElement("h3");
  h.textContent = scenario + ", pair " + pair + (repeat ? ", trial " + repeat : "");
  panel.appendChild(h);
  if (!s) { panel.appendChild(document.createTextNode("The report has no geometry of this scenario.")); return; }
  const k = Math.min(560 / s.arena[0], 560 / s.arena[1]);
  const W = s.arena[0] * k, H = s.arena[1] * k;
  const X = x => x * k, Y = y => H - y * k;
  const svg = el("svg", {width: W + 2, height: H + 2, viewBox: "-1 -1 " + (W + 2) + " " + (H + 2)}, panel);
  el("rect", {x: 0, y: 0, width: W, height: H, fill: rgb(s.ground), "fill-opacity": 0.3, stroke: "#c33"}, svg);
  const pts = p => p.map(q => X(q[0]) + "," + Y(q[1])).join(" ");
  s.regions.forEach(r => el("polygon", {points: pts(r.p), fill: rgb(r.c), "fill-opacity": 0.5}, svg));
  s.obstacles.forEach(o => {
    if (o.w) {
      const path = [o.x || o.p[0]].concat(o.w);
      el("polyline", {points: pts(path), fill: "none", stroke: "#555", "stroke-dasharray": "4 3"}, svg);
    }
    if (o.r !== undefined) el("circle", {cx: X(o.x[0]), cy: Y(o.x[1]), r: Math.max(1, o.r * k), fill: rgb(o.c)}, svg);
    else el("polygon", {points: pts(o.p), fill: rgb(o.c)}, svg);
  });
  const pr = s.pairs[String(pair)];
  if (pr) {
    el("circle", {cx: X(pr[0][0]), cy: Y(pr[0][1]), r: 6, fill: "#00a000"}, svg);
    el("circle", {cx: X(pr[1][0]), cy: Y(pr[1][1]), r: Math.max(3, s.tol * k), fill: "none", stroke: "#dc0000", "stroke-width": 2}, svg);
  }
  const markers = [];
  let tmax = 0;
  eps.forEach(e => {
    if (!e.tr) return;
    tmax = Math.max(tmax, e.tr[e.tr.length - 1][0]);
    el("polyline", {points: pts(e.tr.map(q => [q[1], q[2]])), fill: "none", stroke: colourOf(e.pl),
                    "stroke-width": e === chosen ? 3 : 2, "stroke-opacity": 0.9}, svg);
    markers.push([e, el("circle", {r: 5, fill: colourOf(e.pl), stroke: "#000"}, svg)]);
  });
  const legend = document.createElement("ul");
  legend.className = "legend";
  const item = (colour, text) => {
    const li = document.createElement("li");
    li.innerHTML = '<span style="background:' + colour + '"></span>';
    li.appendChild(document.createTextNode(text));
    legend.appendChild(li);
  };
  item("#00a000", "start"); item("#dc0000", "goal (success radius)");
  if (s.obstacles.some(o => o.w)) item("#555", "moving obstacle path (dashed)");
  eps.forEach(e => item(colourOf(e.pl), e.pl + ": " + e.o + ", " + e.t.toFixed(1) + " s" + (e.why ? " (" + e.why + ")" : "")));
  panel.appendChild(legend);
  if (!markers.length) {
    const p = document.createElement("p");
    p.textContent = "No trajectories in this report (run with --trajectories): start and goal only.";
    panel.appendChild(p);
    return;
  }
  const slider = document.createElement("input");
  slider.type = "range"; slider.min = 0; slider.max = tmax; slider.step = 0.1; slider.value = tmax;
  slider.id = "replay";
  const label = document.createElement("span");
  const update = () => {
    const t = parseFloat(slider.value);
    label.textContent = " t = " + t.toFixed(1) + " s";
    markers.forEach(([e, m]) => {
      let i = 0;
      while (i + 1 < e.tr.length && e.tr[i + 1][0] <= t) i++;
      m.setAttribute("cx", X(e.tr[i][1])); m.setAttribute("cy", Y(e.tr[i][2]));
    });
  };
  slider.addEventListener("input", update);
  const p = document.createElement("p");
  p.appendChild(document.createTextNode("Replay: ")); p.appendChild(slider); p.appendChild(label);
  panel.appendChild(p);
  update();
}

// Every episode, failures first.
const list = document.getElementById("episodes").tBodies[0];
const order = DATA.episodes.map((e, i) => i).sort((a, b) => {
  const x = DATA.episodes[a], y = DATA.episodes[b];
  return ((x.o == "success") - (y.o == "success")) || x.s.localeCompare(y.s) || x.p - y.p || x.k - y.k;
});
order.forEach(i => {
  const e = DATA.episodes[i];
  const tr = list.insertRow();
  tr.className = e.o == "success" ? "ok" : "fail";
  [e.s, e.p, e.k, e.pl, e.o, e.t.toFixed(1), e.len.toFixed(2), e.spl.toFixed(3), e.why].forEach(v => {
    tr.insertCell().textContent = v;
  });
  tr.addEventListener("click", () => showPair(e.s, e.p, e.k, e));
});
if (order.length) {
  const e = DATA.episodes[order[0]];
  showPair(e.s, e.p, e.k, e);
}
document.body.dataset.ready = "1";
)JS";

constexpr const char* kStyle = R"CSS(
body { font-family: system-ui, sans-serif; margin: 1.5em; color: #222; }
table { border-collapse: collapse; font-size: 13px; margin: 0.5em 0 1.5em; }
th, td { border: 1px solid #ccc; padding: 3px 6px; white-space: nowrap; }
th { background: #eee; cursor: pointer; position: sticky; top: 0; }
td.num, th.num { text-align: right; }
tr.fail td { background: #fdecea; }
#episodes tbody tr { cursor: pointer; }
#episodes tbody tr:hover td { background: #e8f0fe; }
.layout { display: flex; gap: 2em; align-items: flex-start; flex-wrap: wrap; }
.scroll { max-height: 640px; overflow-y: auto; }
figure { display: inline-block; margin: 0 1em 1em 0; }
ul.legend { list-style: none; padding: 0; font-size: 13px; }
ul.legend span { display: inline-block; width: 14px; height: 8px; margin-right: 6px; }
#replay { width: 360px; vertical-align: middle; }
)CSS";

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
       << kStyle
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
  page << data << "</script>\n<script>" << kScript
       << "</script>\n</body></html>\n";
  return page.str();
}

}  // namespace povbench
