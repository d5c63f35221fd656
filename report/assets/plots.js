// The results page's second script (after page.js, whose DATA, el and
// colourOf it uses): box plots of time to goal, path length and least
// clearance per scenario and planner, as in OMPL's Planner Arena, and the
// check that no figure cuts its text. Marks the body ready at its end.
"use strict";

// The linear-interpolated quantile of sorted values (report/stats.h's
// Quantile, R's type 7).
function quantile(sorted, q) {
  const at = (sorted.length - 1) * q, i = Math.floor(at);
  return i + 1 < sorted.length ? sorted[i] + (at - i) * (sorted[i + 1] - sorted[i]) : sorted[i];
}

// Tukey's box: quartiles, median, whiskers at the furthest values within
// 1.5 box lengths of the box, and the values beyond.
function boxOf(values) {
  const v = [...values].sort((a, b) => a - b);
  const q1 = quantile(v, 0.25), med = quantile(v, 0.5), q3 = quantile(v, 0.75);
  const reach = 1.5 * (q3 - q1);
  const inside = v.filter(x => x >= q1 - reach && x <= q3 + reach);
  return {n: v.length, q1, med, q3, lo: inside[0], hi: inside[inside.length - 1],
          beyond: v.filter(x => x < q1 - reach || x > q3 + reach)};
}

// Round ticks from lo to at least hi: steps of 1, 2 or 5 times a power of 10.
function ticksOf(lo, hi) {
  if (hi - lo < 1e-6) hi = lo + 1;  // Every value alike: a unit axis.
  const span = hi - lo;
  const raw = span / 5, power = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map(m => m * power).find(s => s >= raw);
  const first = Math.floor(lo / step) * step, ticks = [];
  for (let t = first; t < hi + step * 0.999; t += step) ticks.push(Math.round(t / step) * step);
  return {ticks, step, digits: Math.max(0, -Math.floor(Math.log10(step)))};
}

// The distribution plots' metrics: the episode's value, or undefined when
// it does not count (time and path of failures; a clearance never
// measured, with no obstacle at all).
const METRICS = [
  {title: "Time to goal, s (successful episodes)", value: e => e.o == "success" ? e.t : undefined, none: "no successes"},
  {title: "Path length, m (successful episodes)", value: e => e.o == "success" ? e.len : undefined, none: "no successes"},
  {title: "Least clearance, m (every episode)", value: e => e.cl, none: "no obstacle"},
];

const BOX = 16, STEP = 22, TOP = 22, PLOT = 150, LEFT = 42;

// One scenario's panel: a box per planner on the metric's shared axis.
function panel(metric, scenario, axis, parent) {
  const P = DATA.planners.length;
  const W = LEFT + P * STEP + 12, H = TOP + PLOT + 10;
  const svg = el("svg", {class: "fit", width: W, height: H, viewBox: "0 0 " + W + " " + H, role: "img"}, parent);
  const lo = axis.ticks[0], hi = axis.ticks[axis.ticks.length - 1];
  const Y = v => TOP + PLOT * (1 - (v - lo) / (hi - lo || 1));
  el("text", {x: LEFT, y: 14, "font-size": 12, "font-weight": "bold"}, svg).textContent = scenario;
  axis.ticks.forEach(t => {
    el("line", {x1: LEFT, x2: W - 6, y1: Y(t), y2: Y(t), stroke: "#ddd"}, svg);
    el("text", {x: LEFT - 4, y: Y(t) + 4, "text-anchor": "end", "font-size": 10}, svg).textContent = t.toFixed(axis.digits);
  });
  DATA.planners.forEach((pl, i) => {
    const values = DATA.episodes.filter(e => e.s == scenario && e.pl == pl).map(metric.value).filter(v => v !== undefined);
    const x = LEFT + i * STEP + (STEP - BOX) / 2, cx = x + BOX / 2;
    const g = el("g", {class: "box"}, svg);
    if (!values.length) {
      el("title", {}, g).textContent = scenario + ", " + pl + ": " + metric.none;
      el("text", {x: cx, y: TOP + PLOT - 2, "text-anchor": "middle", "font-size": 10, fill: "#999"}, g).textContent = "\u00d7";
      return;
    }
    const b = boxOf(values), f = v => v.toFixed(2);
    el("title", {}, g).textContent = scenario + ", " + pl + ": n " + b.n + ", median " + f(b.med) + ", quartiles " + f(b.q1) + "\u2013" + f(b.q3) +
        ", whiskers " + f(b.lo) + "\u2013" + f(b.hi) + (b.beyond.length ? ", " + b.beyond.length + " beyond" : "");
    el("path", {d: "M" + cx + " " + Y(b.lo) + "V" + Y(b.q1) + "M" + cx + " " + Y(b.q3) + "V" + Y(b.hi) +
                   "M" + (cx - 4) + " " + Y(b.lo) + "h8M" + (cx - 4) + " " + Y(b.hi) + "h8", stroke: "#222", fill: "none"}, g);
    el("rect", {x, y: Y(b.q3), width: BOX, height: Math.max(1, Y(b.q1) - Y(b.q3)), fill: colourOf(pl), "fill-opacity": 0.75, stroke: "#222"}, g);
    el("line", {x1: x, x2: x + BOX, y1: Y(b.med), y2: Y(b.med), stroke: "#000", "stroke-width": 2}, g);
    b.beyond.forEach(v => el("circle", {cx, cy: Y(v), r: 2, fill: "none", stroke: colourOf(pl)}, g));
  });
}

// A metric's panels, one per scenario, on one axis so they compare.
function distribution(metric, parent) {
  const block = document.createElement("div");
  block.className = "metric";
  parent.appendChild(block);
  const h = document.createElement("h4");
  h.textContent = metric.title;
  block.appendChild(h);
  const values = DATA.episodes.map(metric.value).filter(v => v !== undefined);
  const row = document.createElement("div");
  row.className = "panels";
  block.appendChild(row);
  if (!values.length) {
    row.textContent = "None: " + metric.none + " in this report.";
    return;
  }
  const axis = ticksOf(values.reduce((a, v) => Math.min(a, v), 0), values.reduce((a, v) => Math.max(a, v)));
  DATA.scenario_order.forEach(s => panel(metric, s, axis, row));
}

// Widens (or heightens) a figure whose drawing reaches outside its box:
// labels are laid out from estimated text widths, the browser's fonts
// decide the real ones.
function fit(svg) {
  const vb = svg.viewBox.baseVal, b = svg.getBBox();
  const x0 = Math.min(vb.x, b.x - 2), y0 = Math.min(vb.y, b.y - 2);
  const x1 = Math.max(vb.x + vb.width, b.x + b.width + 2), y1 = Math.max(vb.y + vb.height, b.y + b.height + 2);
  if (x0 < vb.x || y0 < vb.y || x1 > vb.x + vb.width || y1 > vb.y + vb.height) {
    svg.setAttribute("viewBox", x0 + " " + y0 + " " + (x1 - x0) + " " + (y1 - y0));
    svg.setAttribute("width", x1 - x0); svg.setAttribute("height", y1 - y0);
  }
}

const distributions = document.getElementById("distributions");
METRICS.forEach(m => distribution(m, distributions));
document.querySelectorAll("svg.fit").forEach(fit);
document.body.dataset.ready = "1";
