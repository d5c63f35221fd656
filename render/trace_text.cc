#include "render/trace_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace povbench {

namespace {

Rgb FromTrace(const TraceColor& c) {
  return {c.r, c.g, c.b};
}

std::string ScalarUnit(const std::string& name) {
  static const std::map<std::string, std::string> kUnits = {
      {"theta", "rad"},
      {"phi", "rad"},
      {"dphi_dt", "rad/s"},
      {"lambda_px", "px"},
      {"hog_f1", "rad"},
      {"hog_f2", "px"},
      {"safety_scale", "x"},
      {"candidates", "arcs"},
      {"rejected_collision", "arcs"},
      {"obstacle_points", "points"}};
  if (const auto it = kUnits.find(name); it != kUnits.end()) {
    return it->second;
  }
  for (const char* suffix : {"_px", "_m", "_s", "_rad"}) {
    const std::string s(suffix);
    if (name.size() > s.size() &&
        name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return s.substr(1);
    }
  }
  return "";
}

}  // namespace

Rgb ScoreColour(double score) {
  const double s = std::clamp(score, 0.0, 1.0);
  return {static_cast<uint8_t>(std::lround(255 * (1.0 - s))),
          static_cast<uint8_t>(std::lround(255 * s)), 0};
}

std::string ScalarText(const std::string& name, double value) {
  char number[64];
  if (std::isfinite(value) && value == std::round(value) &&
      std::abs(value) < 1e9) {
    std::snprintf(number, sizeof(number), "%.0f", value);
  } else {
    std::snprintf(number, sizeof(number), "%.3f", value);
  }
  const std::string unit = ScalarUnit(name);
  return name + ": " + number + (unit.empty() ? "" : " " + unit);
}

std::vector<TraceLegendEntry> TraceLegendEntries(const PlannerTrace& trace) {
  std::vector<TraceLegendEntry> entries;
  const auto add = [&](const std::string& name, const Rgb& colour, bool line) {
    for (const TraceLegendEntry& e : entries) {
      if (e.name == name) {
        return;
      }
    }
    entries.push_back({name, colour, line});
  };
  bool scored = false;
  for (const TracePolyline& l : trace.lines) {
    if (std::isnan(l.score)) {
      add(l.name, FromTrace(l.color), true);
    } else {
      scored = true;
    }
  }
  for (const TracePoint& p : trace.points) {
    add(p.name, FromTrace(p.color), false);
  }
  if (scored) {
    add("arcs: green best, red worst", ScoreColour(1.0), true);
  }
  return entries;
}

}  // namespace povbench
