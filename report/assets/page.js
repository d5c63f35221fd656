// The results page's script (report/html_page.cc embeds it at build time,
// report/CMakeLists.txt): sortable tables, the episode list, the map with
// its replay slider. Plain JavaScript, no library. Colours come with the
// data (DATA.palette, common/palette.h); obstacles are drawn from their
// discs and polygons, whatever their kind.
"use strict";
const DATA = JSON.parse(document.getElementById("data").textContent);
const SVGNS = "http://www.w3.org/2000/svg";
const PALETTE = DATA.palette.tracks;
const START = DATA.palette.start, GOAL = DATA.palette.goal, MOVING = DATA.palette.moving_path;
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
      const path = [o.x].concat(o.w);
      el("polyline", {points: pts(path), fill: "none", stroke: MOVING, "stroke-dasharray": "4 3"}, svg);
    }
    o.d.forEach(d => el("circle", {cx: X(d[0]), cy: Y(d[1]), r: Math.max(1, d[2] * k), fill: rgb(o.c)}, svg));
    o.p.forEach(p => el("polygon", {points: pts(p), fill: rgb(o.c)}, svg));
  });
  const pr = s.pairs[String(pair)];
  if (pr) {
    el("circle", {cx: X(pr[0][0]), cy: Y(pr[0][1]), r: 6, fill: START}, svg);
    el("circle", {cx: X(pr[1][0]), cy: Y(pr[1][1]), r: Math.max(3, s.tol * k), fill: "none", stroke: GOAL, "stroke-width": 2}, svg);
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
  item(START, "start"); item(GOAL, "goal (success radius)");
  if (s.obstacles.some(o => o.w)) item(MOVING, "moving obstacle path (dashed)");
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
