#include "planners/povnav/authors/authors_hog.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace povbench::povnav::authors {

namespace {

bool Candidate(const cv::Mat& mask, int u, int v, int half_width) {
  return Navigable(mask, u, v) && Navigable(mask, u - half_width, v) &&
         Navigable(mask, u + half_width, v);
}

// The cheapest candidate so far; of equal costs, the first in row-major
// order (top row first, then leftmost).
struct Best {
  std::optional<cv::Point> pixel;
  double cost = std::numeric_limits<double>::infinity();

  void Offer(const cv::Point& p, double c) {
    const bool first =
        pixel && (p.y < pixel->y || (p.y == pixel->y && p.x < pixel->x));
    if (c < cost || (c == cost && first)) {
      pixel = p;
      cost = c;
    }
  }
};

// Offers every candidate of row v (if inside the image) to *best.
void ScanRow(const cv::Mat& mask, const PlanningFrame& frame, int v,
             double row_cost, double pog_angle, const HogParams& params,
             Best* best) {
  if (v < 0 || v >= mask.rows) {
    return;
  }
  for (int u = 0; u < mask.cols; ++u) {
    if (Candidate(mask, u, v, params.half_width)) {
      const double f1 =
          std::abs(ImageAngle(frame, u + 0.5, v + 0.5) - pog_angle);
      best->Offer({u, v}, params.w1 * f1 + row_cost);
    }
  }
}

}  // namespace

bool Navigable(const cv::Mat& mask, int u, int v) {
  if (u < 0 || v < 0 || u >= mask.cols || v >= mask.rows) {
    return false;
  }
  return mask.at<uint8_t>(v, u) >= 128;
}

double ImageAngle(const PlanningFrame& frame, double x, double y) {
  return std::atan2(x - frame.u_s, frame.v_s - y);
}

std::optional<cv::Point> FindHog(const cv::Mat& mask,
                                 const Eigen::Vector2d& pog,
                                 const HogParams& params) {
  if (mask.empty()) {
    return std::nullopt;
  }
  const PlanningFrame frame = PlanningFrame::BottomCentre(mask.cols, mask.rows);
  const int pog_row =
      static_cast<int>(std::clamp(std::floor(pog.y()), 0.0, mask.rows - 1.0));
  const double pog_angle = ImageAngle(frame, pog.x(), pog.y());
  Best best;
  // Rows in order of their distance d from the POG's row: the row term
  // w2 d grows with d and f1 >= 0, so once it alone exceeds the best cost
  // no farther row can win. The argmin is that of the row-major scan,
  // because Best keeps the row-major first of equal costs.
  for (int d = 0; d < mask.rows; ++d) {
    const double row_cost = params.w2 * d;
    if (row_cost > best.cost) {
      break;
    }
    ScanRow(mask, frame, pog_row - d, row_cost, pog_angle, params, &best);
    if (d > 0) {
      ScanRow(mask, frame, pog_row + d, row_cost, pog_angle, params, &best);
    }
  }
  return best.pixel;
}

}  // namespace povbench::povnav::authors
