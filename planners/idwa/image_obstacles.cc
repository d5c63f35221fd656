#include "planners/idwa/image_obstacles.h"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

namespace povbench::idwa {

std::vector<Eigen::Vector2d> ImageObstaclePoints(const std::vector<int>& psi,
                                                 const cv::Mat& depth,
                                                 const CameraModel& camera,
                                                 double merge) {
  if (depth.type() != CV_32F || depth.cols != static_cast<int>(psi.size())) {
    throw std::invalid_argument(
        "i-DWA needs a CV_32F depth image of the mask's size");
  }
  std::vector<Eigen::Vector2d> points;
  std::unordered_set<int64_t> seen;
  const int h = depth.rows;
  for (int u = 0; u < static_cast<int>(psi.size()); ++u) {
    if (psi[u] <= 0) {
      continue;  // Navigable to the top of the image: no obstacle seen.
    }
    const int v = std::min(psi[u], h) - 1;  // First non-navigable above.
    const float d = depth.at<float>(v, u);
    if (!(d > 0.0f)) {
      continue;
    }
    const Eigen::Vector3d p = camera.BackProject(u + 0.5, v + 0.5, d);
    // Deduplicate on a grid of the merge size.
    const int64_t key =
        (static_cast<int64_t>(std::floor(p.x() / merge)) << 32) ^
        static_cast<uint32_t>(static_cast<int32_t>(std::floor(p.y() / merge)));
    if (seen.insert(key).second) {
      points.emplace_back(p.x(), p.y());
    }
  }
  return points;
}

}  // namespace povbench::idwa
