// The results page's first script (report/html_page.cc embeds it at build
// time, report/CMakeLists.txt): sortable tables, the episode list, the map
// with its replay slider. Plain JavaScript, no library. Colours come with
// the data (DATA.palette, common/palette.h), a planner's by its place in
// DATA.planners as in the figures; obstacles are drawn from their discs
// and polygons, whatever their kind. plots.js, the second, uses DATA, el
// and colourOf.
"use strict";
const DATA = JSON.parse(document.getElementById("data").textContent);
const SVGNS = "http://www.w3.org/2000/svg";
const PALETTE = DATA.palette.tracks;
const START = DATA.palette.start, GOAL = DATA.palette.goal, MOVING = DATA.palette.moving_path;
const colourOf = pl => PALETTE[Math.max(0, DATA.planners.indexOf(pl)) % PALETTE.length];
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

// A `trajectory_d2` (docs/formats.md): six integers a sample, each field's
// second differences of thousandths; summed twice, divided by 1000.
// Decoded once, on first use: [[t, x, y], ...].
function samples(e) {
  if (!e.tr) return null;
  if (!e.samples) {
    const u = [0, 0, 0], du = [0, 0, 0];
    e.samples = [];
    for (let k = 0; k + 5 < e.tr.length; k += 6) {
      for (let i = 0; i < 3; i++) { du[i] += e.tr[k + i]; u[i] += du[i]; }
      e.samples.push([u[0] / 1000, u[1] / 1000, u[2] / 1000]);
    }
  }
  return e.samples;
}

// The map's drawing of a scenario: arena, regions, obstacles, the pair's
// start and goal; returns the world-to-picture functions.
function drawScenario(s, pair, svg) {
  const k = Math.min(560 / s.arena[0], 560 / s.arena[1]);
  const W = s.arena[0] * k, H = s.arena[1] * k;
  const X = x => x * k, Y = y => H - y * k;
  svg.setAttribute("width", W + 2); svg.setAttribute("height", H + 2);
  svg.setAttribute("viewBox", "-1 -1 " + (W + 2) + " " + (H + 2));
  el("rect", {x: 0, y: 0, width: W, height: H, fill: rgb(s.ground), "fill-opacity": 0.3, stroke: "#c33"}, svg);
  const pts = p => p.map(q => X(q[0]) + "," + Y(q[1])).join(" ");
  s.regions.forEach(r => el("polygon", {points: pts(r.p), fill: rgb(r.c), "fill-opacity": 0.5}, svg));
  s.obstacles.forEach(o => {
    if (o.w) {
      el("polyline", {points: pts([o.x].concat(o.w)), fill: "none", stroke: MOVING, "stroke-dasharray": "4 3"}, svg);
    }
    o.d.forEach(d => el("circle", {cx: X(d[0]), cy: Y(d[1]), r: Math.max(1, d[2] * k), fill: rgb(o.c)}, svg));
    o.p.forEach(p => el("polygon", {points: pts(p), fill: rgb(o.c)}, svg));
  });
  const pr = s.pairs[String(pair)];
  if (pr) {
    el("circle", {cx: X(pr[0][0]), cy: Y(pr[0][1]), r: 6, fill: START}, svg);
    el("circle", {cx: X(pr[1][0]), cy: Y(pr[1][1]), r: Math.max(3, s.tol * k), fill: "none", stroke: GOAL, "stroke-width": 2}, svg);
  }
  return {X, Y, pts};
}

function legendOf(s, eps) {
  const legend = document.createElement("ul");
  legend.className = "legend";
  const item = (colour, text) => {
    const li = document.createElement("li");
    li.innerHTML = '<span style="background:' + colour + '"></span>';
    li.appendChild(document.createTextNode(text));
    legend.appendChild(li);
  };
  item(START, "start"); item(GOAL, "goal (success radius)");
  if (s.obstacles.some(o => o.w)) item(MOVING, "moving obstacle path (dashed)");
  eps.forEach(e => item(colourOf(e.pl), e.pl + ": " + e.o + ", " + e.t.toFixed(1) + " s" + (e.why ? " (" + e.why + ")" : "")));
  return legend;
}

// The replay slider: each marker where its robot was at time t.
function replay(panel, markers, tmax, X, Y) {
  const slider = document.createElement("input");
  slider.type = "range"; slider.min = 0; slider.max = tmax; slider.step = 0.1; slider.value = tmax;
  slider.id = "replay";
  const label = document.createElement("span");
  const update = () => {
    const t = parseFloat(slider.value);
    label.textContent = " t = " + t.toFixed(1) + " s";
    markers.forEach(([tr, m]) => {
      let i = 0;
      while (i + 1 < tr.length && tr[i + 1][0] <= t) i++;
      m.setAttribute("cx", X(tr[i][1])); m.setAttribute("cy", Y(tr[i][2]));
    });
  };
  slider.addEventListener("input", update);
  const p = document.createElement("p");
  p.appendChild(document.createTextNode("Replay: ")); p.appendChild(slider); p.appendChild(label);
  panel.appendChild(p);
  update();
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
  const svg = el("svg", {}, panel);
  const {X, Y, pts} = drawScenario(s, pair, svg);
  const markers = [];
  let tmax = 0;
  eps.forEach(e => {
    const tr = samples(e);
    if (!tr || !tr.length) return;
    tmax = Math.max(tmax, tr[tr.length - 1][0]);
    el("polyline", {points: pts(tr.map(q => [q[1], q[2]])), fill: "none", stroke: colourOf(e.pl),
                    "stroke-width": e === chosen ? 3 : 2, "stroke-opacity": 0.9}, svg);
    markers.push([tr, el("circle", {r: 5, fill: colourOf(e.pl), stroke: "#000"}, svg)]);
  });
  panel.appendChild(legendOf(s, eps));
  if (!markers.length) {
    const p = document.createElement("p");
    p.textContent = "No trajectories in this report (run with --trajectories): start and goal only.";
    panel.appendChild(p);
    return;
  }
  replay(panel, markers, tmax, X, Y);
}

// An episode's name in the page's address: #scenario/pair/trial/planner.
const nameOf = e => [e.s, e.p, e.k, e.pl].map(encodeURIComponent).join("/");

// Every episode, failures first; the chosen one's row highlighted.
const list = document.getElementById("episodes").tBodies[0];
const rowOf = new Map();
function choose(e) {
  list.querySelectorAll("tr.chosen").forEach(r => { r.classList.remove("chosen"); r.removeAttribute("aria-selected"); });
  const row = rowOf.get(e);
  row.classList.add("chosen"); row.setAttribute("aria-selected", "true");
  showPair(e.s, e.p, e.k, e);
}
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
  rowOf.set(e, tr);
  tr.addEventListener("click", () => { history.replaceState(null, "", "#" + nameOf(e)); choose(e); });
});
// The episode the address names, else the first failure (or success).
function namedEpisode() {
  let parts;
  try { parts = location.hash.slice(1).split("/").map(decodeURIComponent); } catch (err) { return null; }
  if (parts.length < 4) return null;
  const pl = parts.slice(3).join("/");  // A planner's name may hold a "/".
  return DATA.episodes.find(e => e.s == parts[0] && e.p == parts[1] && e.k == parts[2] && e.pl == pl);
}
const named = namedEpisode();
if (named || order.length) {
  const e = named || DATA.episodes[order[0]];
  choose(e);
  if (named) rowOf.get(e).scrollIntoView({block: "nearest"});
}
