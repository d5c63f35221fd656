#include "render/frame_layout.h"

#include <algorithm>
#include <cmath>

namespace povbench {

namespace {

// The cells of `count` panels in `columns` columns to the right of
// `left`, the last row's sharing its width.
std::vector<cv::Rect> Cells(cv::Size frame, int left, int count, int columns) {
  std::vector<cv::Rect> cells;
  const int rows = (count + columns - 1) / columns;
  const int width = frame.width - left;
  for (int i = 0; i < count; ++i) {
    const int r = i / columns, c = i % columns;
    const int in_row = std::min(columns, count - r * columns);
    const int x0 = left + width * c / in_row;
    const int x1 = left + width * (c + 1) / in_row;
    const int y0 = frame.height * r / rows;
    const int y1 = frame.height * (r + 1) / rows;
    cells.emplace_back(x0, y0, x1 - x0, y1 - y0);
  }
  return cells;
}

}  // namespace

FrameLayout LayOutFrame(
    cv::Size frame, cv::Size2d map, int count,
    const std::function<double(int panel, cv::Size2d cell)>& shown) {
  FrameLayout best;
  double best_score = -1.0;
  for (int percent = 15; percent <= 85; ++percent) {
    // The map as wide as it is drawn at this split, the panels in the rest.
    const double k = std::min(frame.width * percent / 100.0 / map.width,
                              frame.height / map.height);
    const cv::Size map_size(static_cast<int>(std::floor(map.width * k)),
                            static_cast<int>(std::floor(map.height * k)));
    const cv::Rect map_box(0, (frame.height - map_size.height) / 2,
                           map_size.width, map_size.height);
    for (int columns = 1; columns <= std::max(1, count); ++columns) {
      const std::vector<cv::Rect> cells =
          Cells(frame, map_size.width, count, columns);
      double panels = 0.0;
      for (size_t i = 0; i < cells.size(); ++i) {
        panels += shown(static_cast<int>(i), cells[i].size());
      }
      const double score =
          static_cast<double>(map_box.area()) * (count > 0 ? panels : 1.0);
      if (score > best_score) {
        best_score = score;
        best = {map_box, cells};
      }
    }
  }
  return best;
}

}  // namespace povbench
