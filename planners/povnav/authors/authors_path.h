#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "planners/povnav/planning_frame.h"

namespace povbench::povnav::authors {

// What "rows marched" counts in the path's side check x +- m * (rows
// marched) (README.md, choice 4): the pixel rows from the HOG's row down to
// the node's (kRows), or the 5-px steps taken (kSteps, the k-th node).
enum class MarchUnit { kRows, kSteps };

struct PathParams {
  int step = 5;  // px between node rows
  int m = 4;     // px of side check per row (or step) marched
  MarchUnit unit = MarchUnit::kRows;
};

// The path of the authors' code, from the HOG down to the bottom of the
// image: the HOG, then one node per `step` rows below it, skipped rows left
// out. It is never empty (the HOG is always its first node).
struct AuthorsPath {
  std::vector<cv::Point> nodes;

  // The node nearest the robot, which guides the servo: the lowest node in
  // the image (the last one not skipped), or the HOG itself.
  const cv::Point& guide() const { return nodes.back(); }
};

// The column at `row` of the straight line from the centre of pixel `from`
// toward p^s (frame.u_s, frame.v_s), rounded to the nearest column: the one
// whose pixel centre is nearest, i.e. the column the line's point lies in.
int ExtrapolatedColumn(const PlanningFrame& frame, const cv::Point& from,
                       int row);

// The first column of x, x+1, x-1, x+2, x-2, ... (every column of the image
// at most) at which the columns c, c - offset and c + offset of `row` are
// navigable; nullopt when none is.
std::optional<int> SlideColumn(const cv::Mat& mask, int row, int x, int offset);

// Rows hog.y + step, hog.y + 2 step, ... up to the bottom row: each node is
// extrapolated from the previous node kept toward p^s (ExtrapolatedColumn)
// and slid sideways (SlideColumn) with offset m * (rows marched from the
// HOG); a row where no column qualifies is skipped. p^s is the bottom
// centre of `mask` (CV_8U).
AuthorsPath PlanPath(const cv::Mat& mask, const cv::Point& hog,
                     const PathParams& params);

}  // namespace povbench::povnav::authors
