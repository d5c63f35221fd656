#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "world/scenario/scenario.h"

namespace povbench {

// The shortest collision-free path of a disc of `radius` (the robot's
// inscribed disc) among a scenario's static obstacles and walls: the
// reference length of SPL.
//
// Exact, by a tangent visibility graph: the disc's free space is bounded by
// circles (circular obstacles grown by the radius, and a circle of the
// radius about every convex polygon vertex) and straight offsets of polygon
// edges, so a shortest path is made of free tangent segments between these
// circles and arcs along them. The graph holds every free bitangent and the
// free arcs between neighbouring tangent points; Dijkstra does the rest.
// Arcs are checked for freedom at 1 cm steps.
class ShortestPathPlanner {
 public:
  ShortestPathPlanner(const Scenario& scenario, double radius);

  // True when the disc centred at p is in free space.
  bool IsFree(const Eigen::Vector2d& p) const;

  // The path as a polyline (arcs sampled finely), or nullopt when start or
  // goal is not free or no path joins them.
  std::optional<std::vector<Eigen::Vector2d>> Path(
      const Eigen::Vector2d& start, const Eigen::Vector2d& goal) const;
  std::optional<double> Length(const Eigen::Vector2d& start,
                               const Eigen::Vector2d& goal) const;

  size_t node_count() const { return nodes_.size(); }
  size_t edge_count() const { return edge_count_; }

 private:
  struct Circle {
    Eigen::Vector2d center;
    double radius;
  };
  struct Node {
    int circle;  // -1 for the start and goal.
    double angle;
    Eigen::Vector2d point;
  };
  struct Edge {
    int to;
    double length;
    double sweep;  // Signed arc angle (counter-clockwise > 0); 0: segment.
  };

  // Which obstacles the current segment test has measured: a stamp per
  // obstacle, so that starting the next test forgets them in O(1). One per
  // caller (the graph's build, each query), which keeps the planner's
  // const queries free of shared scratch.
  class ObstacleStamps {
   public:
    explicit ObstacleStamps(size_t obstacles) : stamps_(obstacles, 0) {}
    void NextSegment();
    // True the first time obstacle k is seen since NextSegment().
    bool FirstVisit(int k);

   private:
    std::vector<uint32_t> stamps_;
    uint32_t current_ = 0;
  };

  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   ObstacleStamps* tested) const;
  bool ArcFree(int circle, double from, double to) const;
  double PointClearanceMargin(const Eigen::Vector2d& p) const;
  // Calls visit(obstacles of the cell) for each grid cell the segment
  // passes through, from a, until one returns false; false if one did.
  template <typename Visit>
  bool EveryCellAlong(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      Visit visit) const;
  void BuildGraph();

  struct SearchResult {
    double length;
    std::vector<Node> nodes;     // Along the path, start first.
    std::vector<double> sweeps;  // sweeps[i]: arc from nodes[i] to [i + 1].
  };
  std::optional<SearchResult> Search(const Eigen::Vector2d& start,
                                     const Eigen::Vector2d& goal) const;
  struct QueryGraph;
  const Node& NodeAt(const QueryGraph& g, int id) const;
  void AddEndTangents(QueryGraph* g) const;
  void JoinTemporaryArcs(QueryGraph* g) const;
  std::optional<SearchResult> Dijkstra(const QueryGraph& g) const;

  double radius_;
  bool walls_;
  Eigen::Vector2d arena_size_;
  std::vector<Obstacle> obstacles_;  // Static only.
  std::vector<Circle> circles_;
  std::vector<Node> nodes_;
  std::vector<std::vector<int>> circle_nodes_;  // Sorted by angle.
  std::vector<std::vector<Edge>> adjacency_;
  size_t edge_count_ = 0;
  // Uniform grid of obstacles (by their grown bounding boxes).
  Eigen::Vector2d grid_origin_;
  double grid_cell_ = 1.0;
  int grid_nx_ = 1;
  int grid_ny_ = 1;
  std::vector<std::vector<int>> grid_;
};

}  // namespace povbench
