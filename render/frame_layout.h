#pragma once

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

namespace povbench {

// Where a video frame's pieces go: the map at the left, the planners'
// panels in a grid of cells beside it.
struct FrameLayout {
  cv::Rect map;
  std::vector<cv::Rect> panels;
};

// Lays out a frame of `frame` px for a map of `map`'s aspect and `count`
// panels, the panels in rows of equal cells (the last row's cells share
// its width). Of every split of the width and every number of columns it
// takes the one where the map's area times the panels' shown area
// (`shown(i, cell)`: the area panel i's pictures get in a cell of that
// size) is largest: the map gets about as much of the frame as the
// panels together, and no part stays empty that a larger panel could
// fill.
FrameLayout LayOutFrame(
    cv::Size frame, cv::Size2d map, int count,
    const std::function<double(int panel, cv::Size2d cell)>& shown);

}  // namespace povbench
