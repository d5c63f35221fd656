#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planners/api/observation.h"
#include "planners/motion/footprint_distance.h"

namespace povbench::motion {

// An arc's clearance: the least distance from the footprint to an obstacle
// over its poses up to the first in contact, at most the cap; and that
// pose's index, or -1 when the arc stays clear.
struct ArcClearance {
  double least;
  int contact;
};

// Where a DWA's obstacles come from, in the body frame at decision time.
// The one thing that differs between the image DWA (points from the
// navigability image and depth) and the full-knowledge DWA (true shapes).
class ObstacleField {
 public:
  virtual ~ObstacleField() = default;
  // Distance from the footprint (half extents hx, hy) at `pose` to the
  // nearest obstacle, or `cap` when none is nearer than cap.
  virtual double Clearance(const FootprintPose& pose, double hx, double hy,
                           double cap) const = 0;
  // The same along a rolled-out arc, stopping at the first pose in
  // contact. Obstacles far from the whole arc are dropped once, not once
  // per pose, and each pose only looks for obstacles nearer than the least
  // so far along the arc: a DWA scores an arc by that least alone.
  virtual ArcClearance ClearanceAlong(const std::vector<FootprintPose>& poses,
                                      double hx, double hy,
                                      double cap) const = 0;
  virtual bool empty() const = 0;
};

// Obstacle points, bucketed in a uniform grid so a clearance query looks at
// the few cells near the footprint.
class PointObstacleField : public ObstacleField {
 public:
  explicit PointObstacleField(std::vector<Eigen::Vector2d> points,
                              double cell = 0.25);

  double Clearance(const FootprintPose& pose, double hx, double hy,
                   double cap) const override;
  ArcClearance ClearanceAlong(const std::vector<FootprintPose>& poses,
                              double hx, double hy, double cap) const override;
  bool empty() const override { return points_.empty(); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  double cell_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int nx_ = 0;
  int ny_ = 0;
  // The points by cell, cell c's being by_cell_[cell_begin_[c] ..
  // cell_begin_[c + 1]) in their order in points_, and each cell's box of
  // its points.
  std::vector<Eigen::Vector2d> by_cell_;
  std::vector<uint32_t> cell_begin_;
  std::vector<Eigen::Vector2d> cell_lo_;
  std::vector<Eigen::Vector2d> cell_hi_;

  // The cells that hold points of the box [lo, hi], clamped to the grid.
  struct CellRange {
    int x0, x1, y0, y1;
  };
  CellRange CellsOf(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) const;

  // Scratch for ClearanceAlong(): the non-empty cells in reach of the arc.
  void GatherNearCells(const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi) const;
  mutable std::vector<uint32_t> near_cells_;
};

// True obstacle geometry (circles and convex polygons).
class ShapeObstacleField : public ObstacleField {
 public:
  explicit ShapeObstacleField(std::vector<Shape> shapes);

  double Clearance(const FootprintPose& pose, double hx, double hy,
                   double cap) const override;
  ArcClearance ClearanceAlong(const std::vector<FootprintPose>& poses,
                              double hx, double hy, double cap) const override;
  bool empty() const override { return shapes_.empty(); }

 private:
  std::vector<Shape> shapes_;
  struct Box {
    Eigen::Vector2d lo;
    Eigen::Vector2d hi;
    bool of_polygon;  // Else the circle's box, never tighter than it.
  };
  std::vector<Shape::Circle> bounds_;  // Bounding circles, for pruning.
  std::vector<Box> boxes_;             // And boxes.
  mutable std::vector<int> near_;      // Scratch for ClearanceAlong().
};

}  // namespace povbench::motion
