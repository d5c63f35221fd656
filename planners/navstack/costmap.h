#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "world/geometry/pose2.h"
#include "world/sensors/laser_scan.h"

namespace povbench::navstack {

// costmap_2d's cost values.
inline constexpr uint8_t kFreeCost = 0;
inline constexpr uint8_t kInscribedCost = 253;
inline constexpr uint8_t kLethalCost = 254;

// How a costmap is built (BARN's move_base configuration by default; see
// planners/navstack/README.md).
struct CostmapSpec {
  double resolution = 0.05;           // m per cell.
  double obstacle_range = 2.5;        // m: returns nearer than this mark.
  double raytrace_range = 3.0;        // m: beams clear up to this far.
  double inflation_radius = 0.30;     // m around every lethal cell.
  double cost_scaling_factor = 10.0;  // 1/m, of the exponential decay.
  double inscribed_radius = 0.265;    // m, of the padded footprint.
};

// A 2-D costmap in the odometry frame in the manner of costmap_2d: an
// obstacle layer (lethal cells marked by laser returns, cleared by the
// beams that pass through them) and the cost layer that the inflation
// makes from it: lethal 254, inscribed 253 within the inscribed radius,
// then 252 exp(-k (d - inscribed)) out to the inflation radius, 0 beyond.
// Unknown space counts as free (track_unknown_space off). Fixed (the
// global costmap) or rolling with the robot (Recentre: the local one).
class Costmap {
 public:
  // A square of `size` metres centred at `center`.
  Costmap(const CostmapSpec& spec, double size, const Eigen::Vector2d& center);

  // Clears along every beam (to its return or to raytrace_range), then
  // marks the returns within obstacle_range; the beams start at the
  // sensor, `scan.spec.mount_forward` ahead of `pose`. Returns whether any
  // obstacle cell changed.
  bool Update(const Pose2& pose, const LaserScan& scan);
  // Recomputes the cost layer from the obstacle layer, within `radius` of
  // `center` (everywhere when radius <= 0).
  void Inflate(const Eigen::Vector2d& center = Eigen::Vector2d::Zero(),
               double radius = 0.0);
  // Moves a rolling costmap so that `center` is its centre, keeping the
  // cells both windows share (costmap_2d's updateOrigin).
  void Recentre(const Eigen::Vector2d& center);
  // Forgets every obstacle cell farther than `distance` (per axis, as
  // costmap_2d's reset square) from `center`: move_base's clear-costmap
  // recovery. The cost layer follows at the next Inflate().
  void ResetBeyond(const Eigen::Vector2d& center, double distance);
  // Marks one cell lethal (a static map's cell; tests).
  void SetObstacle(int col, int row) { obstacles_.at<uint8_t>(row, col) = 255; }

  // The cost of the cell holding `p`; free outside the map. (These three
  // are inline: the local planner asks them for every outline point.)
  uint8_t CostAt(const Eigen::Vector2d& p) const {
    const Eigen::Vector2i c = CellOf(p);
    return Holds(c) ? cost_.at<uint8_t>(c.y(), c.x()) : kFreeCost;
  }
  bool Contains(const Eigen::Vector2d& p) const { return Holds(CellOf(p)); }
  // Cell of a point (may lie outside) and centre of a cell.
  Eigen::Vector2i CellOf(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = (p - origin_) / spec_.resolution;
    return {static_cast<int>(std::floor(q.x())),
            static_cast<int>(std::floor(q.y()))};
  }
  bool Holds(const Eigen::Vector2i& c) const {
    return c.x() >= 0 && c.y() >= 0 && c.x() < cols() && c.y() < rows();
  }
  Eigen::Vector2d CenterOf(int col, int row) const;
  uint8_t cost(int col, int row) const { return cost_.at<uint8_t>(row, col); }
  // Distance from `p`'s cell to the nearest lethal cell as the last
  // Inflate() measured it, m (0 outside the map, large when none is near).
  double ObstacleDistanceAt(const Eigen::Vector2d& p) const;

  int cols() const { return obstacles_.cols; }
  int rows() const { return obstacles_.rows; }
  const CostmapSpec& spec() const { return spec_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  const cv::Mat& obstacles() const { return obstacles_; }  // 255 lethal.
  const cv::Mat& costs() const { return cost_; }

 private:
  void ClearRay(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                bool* changed);

  CostmapSpec spec_;
  Eigen::Vector2d origin_;  // World position of cell (0, 0)'s corner.
  cv::Mat obstacles_;       // CV_8U, 255 lethal, 0 not.
  cv::Mat cost_;            // CV_8U, costmap_2d's values.
  cv::Mat distance_;        // CV_32F, cells to the nearest lethal cell.
};

}  // namespace povbench::navstack
