#include "planners/povnav/authors/authors_path.h"

#include <algorithm>
#include <cmath>

#include "planners/povnav/authors/authors_hog.h"

namespace povbench::povnav::authors {

namespace {

bool SidesClear(const cv::Mat& mask, int row, int c, int offset) {
  return Navigable(mask, c, row) && Navigable(mask, c - offset, row) &&
         Navigable(mask, c + offset, row);
}

int RowsMarched(MarchUnit unit, int step, int hog_row, int row) {
  const int rows = row - hog_row;
  return unit == MarchUnit::kRows ? rows : rows / step;
}

}  // namespace

int ExtrapolatedColumn(const PlanningFrame& frame, const cv::Point& from,
                       int row) {
  const double x0 = from.x + 0.5;
  const double y0 = from.y + 0.5;
  // `from` lies above p^s (y0 < v_s), so the line is never horizontal.
  const double t = (row + 0.5 - y0) / (frame.v_s - y0);
  const double x = x0 + t * (frame.u_s - x0);
  return std::clamp(static_cast<int>(std::floor(x)), 0, frame.width - 1);
}

std::optional<int> SlideColumn(const cv::Mat& mask, int row, int x,
                               int offset) {
  // Then no column has both c - offset >= 0 and c + offset <= W - 1.
  if (2 * offset > mask.cols - 1) {
    return std::nullopt;
  }
  for (int d = 0; d < mask.cols; ++d) {
    if (SidesClear(mask, row, x + d, offset)) {
      return x + d;
    }
    if (d > 0 && SidesClear(mask, row, x - d, offset)) {
      return x - d;
    }
  }
  return std::nullopt;
}

AuthorsPath PlanPath(const cv::Mat& mask, const cv::Point& hog,
                     const PathParams& params) {
  const PlanningFrame frame = PlanningFrame::BottomCentre(mask.cols, mask.rows);
  // A step below 1 px would never reach the bottom.
  const int step = std::max(params.step, 1);
  AuthorsPath path;
  path.nodes.push_back(hog);
  for (int row = hog.y + step; row < mask.rows; row += step) {
    const int x = ExtrapolatedColumn(frame, path.nodes.back(), row);
    const int offset = params.m * RowsMarched(params.unit, step, hog.y, row);
    if (const auto c = SlideColumn(mask, row, x, offset)) {
      path.nodes.emplace_back(*c, row);
    }
  }
  return path;
}

}  // namespace povbench::povnav::authors
