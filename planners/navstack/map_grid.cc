#include "planners/navstack/map_grid.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace povbench::navstack {

using Eigen::Vector2d;
using Eigen::Vector2i;

cv::Mat RobotCells(const Costmap& map, const Pose2& pose,
                   const Vector2d& footprint) {
  cv::Mat inside = cv::Mat::zeros(map.rows(), map.cols(), CV_8U);
  const Vector2d half = 0.5 * footprint;
  const Eigen::Rotation2Dd r(pose.yaw);
  std::vector<cv::Point> corners;
  for (const Vector2d& k :
       {Vector2d(half.x(), half.y()), Vector2d(-half.x(), half.y()),
        Vector2d(-half.x(), -half.y()), Vector2d(half.x(), -half.y())}) {
    const Vector2i c = map.CellOf(pose.xy() + r * k);
    corners.emplace_back(c.x(), c.y());
  }
  cv::fillConvexPoly(inside, corners, cv::Scalar(255));
  return inside;
}

void GridDistances(const Costmap& map, const std::vector<Vector2i>& seeds,
                   std::vector<int>* distance, const cv::Mat& robot) {
  const int cols = map.cols();
  const int rows = map.rows();
  const size_t n = static_cast<size_t>(cols) * rows;
  distance->assign(n, -1);
  int* d = distance->data();
  // Which cells the distances may enter: MapGrid's below the inscribed
  // cost, and the cells under the robot whatever their cost. The costmaps
  // are continuous single-channel images, so cell i is element i.
  const uint8_t* cost = map.costs().ptr<uint8_t>();
  const uint8_t* under = robot.empty() ? nullptr : robot.ptr<uint8_t>();
  auto open = [&](size_t i) {
    return cost[i] < kInscribedCost || (under != nullptr && under[i] != 0);
  };
  // Breadth first: every cell enters the queue at most once.
  std::vector<int> queue;
  queue.reserve(n);
  for (const Vector2i& c : seeds) {
    if (!map.Holds(c)) {
      continue;
    }
    const int i = c.y() * cols + c.x();
    if (d[i] < 0) {
      d[i] = 0;
      queue.push_back(i);
    }
  }
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int x = i % cols;
    const int next = d[i] + 1;
    const int neighbours[4] = {x + 1 < cols ? i + 1 : -1, x > 0 ? i - 1 : -1,
                               i + cols < static_cast<int>(n) ? i + cols : -1,
                               i - cols};
    for (const int j : neighbours) {
      if (j >= 0 && d[j] < 0 && open(j)) {
        d[j] = next;
        queue.push_back(j);
      }
    }
  }
}

}  // namespace povbench::navstack
