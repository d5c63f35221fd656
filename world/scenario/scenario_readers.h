#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/json_node.h"
#include "world/geometry/geometry.h"
#include "world/scenario/scenario.h"

namespace povbench {

// The pieces of ParseScenario() that read one value or one obstacle, for
// scenario.cc only: checked numbers, polygons and the arena bound, and
// the explicit and generated obstacles. Each fails through the node, so
// messages name the file and the JSON path.

double Positive(const JsonNode& node);
double NonNegative(const JsonNode& node);
// Optional keys: `*x` keeps its default unless `key` is present.
void ReadPositive(const JsonNode& node, std::string_view key, double* x);
void ReadNonNegative(const JsonNode& node, std::string_view key, double* x);
// A [lo, hi] range with lo > 0.
Eigen::Vector2d PositiveRange(const JsonNode& node);
// A simple polygon of 3 to 1000 points, made counter-clockwise.
Polygon ReadSimplePolygon(const JsonNode& node);
// Fails naming `what` unless every point is in the arena.
void ExpectInsideArena(const Scenario& s, const JsonNode& node,
                       const Polygon& points, const std::string& what);

// One entry of `obstacles`.
Obstacle ReadObstacle(const JsonNode& node, const Scenario& s);
// One entry of `generate`: its obstacles, placed around those of `s`.
std::vector<Obstacle> RunGenerator(const JsonNode& node, const Scenario& s);

}  // namespace povbench
