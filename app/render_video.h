#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "app/render_replay.h"

namespace povbench {

struct VideoOptions {
  cv::Size frame{1920, 1080};  // Even sides: H.264's 4:2:0 chroma.
  int fps = 10;
  // The panels' text, px: what reads at 1080p (the map's grows with its
  // size, render/map_style.h).
  double text_size = 16.0;
  bool quiet = false;  // No progress on stderr.
};

// One frame per control tick: the map so far at the left, every planner's
// planning panel of that tick in a grid beside it (a planner whose episode
// ended shows its last tick), laid out to fill the frame
// (render/frame_layout.h).
class VideoFrames {
 public:
  VideoFrames(const EpisodeReplays& replays, const std::vector<Replay>& runs,
              const VideoOptions& options);

  size_t count() const { return count_; }
  cv::Mat Frame(size_t t) const;

 private:
  const EpisodeReplays& replays_;
  const std::vector<Replay>& runs_;
  VideoOptions options_;
  size_t count_ = 0;
  double dt_ = 0.1;
  double pixels_per_metre_ = 20.0;
  cv::Rect map_box_;
  std::vector<cv::Rect> panels_;
};

// Writes the episode video (H.264); returns the number of frames. Prints
// "frame N/M" to stderr as it goes unless quiet.
size_t WriteVideo(const VideoFrames& frames, const VideoOptions& options,
                  const std::string& out);

}  // namespace povbench
