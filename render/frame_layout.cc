#include "render/frame_layout.h"

#include <algorithm>
#include <cmath>

namespace povbench {

namespace {

// The area of `shape` scaled to fit in `box`.
double FittedArea(cv::Size2d shape, cv::Size2d box) {
  const double k = std::min(box.width / shape.width, box.height / shape.height);
  return k * k * shape.area();
}

struct Candidate {
  int map_width = 0;
  int columns = 1;
  double covered = -1.0;
};

Candidate Best(cv::Size frame, cv::Size2d map, cv::Size2d side,
               cv::Size2d stacked, int count) {
  Candidate best;
  for (int percent = 15; percent <= 85; ++percent) {
    // The map as wide as it is drawn at this split, the panels in the rest.
    const double k = std::min(frame.width * percent / 100.0 / map.width,
                              frame.height / map.height);
    const int map_width = static_cast<int>(std::floor(map.width * k));
    for (int columns = 1; columns <= count; ++columns) {
      const int rows = (count + columns - 1) / columns;
      const cv::Size2d cell(
          static_cast<double>(frame.width - map_width) / columns,
          static_cast<double>(frame.height) / rows);
      const double panel =
          std::max(FittedArea(side, cell), FittedArea(stacked, cell));
      const double covered = k * k * map.area() + count * panel;
      if (covered > best.covered) {
        best = {map_width, columns, covered};
      }
    }
  }
  return best;
}

}  // namespace

FrameLayout LayOutFrame(cv::Size frame, cv::Size2d map, cv::Size2d side,
                        cv::Size2d stacked, int count) {
  FrameLayout layout;
  if (count <= 0) {
    layout.map = cv::Rect(cv::Point(), frame);
    return layout;
  }
  const Candidate best = Best(frame, map, side, stacked, count);
  const int map_height = std::min(
      frame.height,
      static_cast<int>(std::floor(best.map_width * map.height / map.width)));
  layout.map =
      cv::Rect(0, (frame.height - map_height) / 2, best.map_width, map_height);
  const int rows = (count + best.columns - 1) / best.columns;
  const int right = frame.width - best.map_width;
  for (int i = 0; i < count; ++i) {
    const int c = i % best.columns, r = i / best.columns;
    const int x0 = best.map_width + right * c / best.columns;
    const int x1 = best.map_width + right * (c + 1) / best.columns;
    const int y0 = frame.height * r / rows;
    const int y1 = frame.height * (r + 1) / rows;
    layout.panels.emplace_back(x0, y0, x1 - x0, y1 - y0);
  }
  return layout;
}

}  // namespace povbench
