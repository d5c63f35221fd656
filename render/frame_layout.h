#pragma once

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
// panels, each shown in one of two arrangements (`side`: its images side
// by side, `stacked`: one above the other; a panel is drawn in whichever
// fits its cell larger): of every split of the width and every grid of
// cells, the one whose map and panels cover the most of the frame, so
// that no part of it stays empty that a larger panel could fill.
FrameLayout LayOutFrame(cv::Size frame, cv::Size2d map, cv::Size2d side,
                        cv::Size2d stacked, int count);

}  // namespace povbench
