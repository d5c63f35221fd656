#include "app/render_video.h"

#include <algorithm>
#include <cstdio>

#include <opencv2/videoio.hpp>

#include "common/input_error.h"
#include "render/frame_layout.h"
#include "render/map_render.h"
#include "render/offset_canvas.h"
#include "render/planning_panel.h"
#include "render/raster_canvas.h"
#include <unistd.h>

namespace povbench {

namespace {

double LastTime(const std::vector<Replay>& runs) {
  double t = 0.0;
  for (const Replay& r : runs) {
    t = std::max(t, r.result.time_s);
  }
  return t;
}

// "frame N/M" on stderr: in place on a terminal, else a line every 100
// frames and at the end.
class FrameProgress {
 public:
  FrameProgress(size_t total, bool quiet)
      : total_(total), quiet_(quiet), terminal_(::isatty(STDERR_FILENO)) {}

  void Done(size_t frames) const {
    if (quiet_) {
      return;
    }
    const bool last = frames == total_;
    if (terminal_ && (frames % 10 == 0 || last)) {
      std::fprintf(stderr, "\rpovbench render: frame %zu/%zu%s", frames, total_,
                   last ? "\n" : "");
    } else if (!terminal_ && (frames % 100 == 0 || last)) {
      std::fprintf(stderr, "povbench render: frame %zu/%zu\n", frames, total_);
    }
  }

 private:
  size_t total_;
  bool quiet_;
  bool terminal_;
};

}  // namespace

VideoFrames::VideoFrames(const EpisodeReplays& replays,
                         const std::vector<Replay>& runs,
                         const VideoOptions& options)
    : replays_(replays), runs_(runs), options_(options) {
  for (const Replay& r : runs) {
    count_ = std::max(count_, r.ticks.size());
  }
  dt_ = 1.0 / replays.prepared().scenario.robot.control_rate;
  if (count_ == 0) {
    return;
  }
  const Scenario& s = replays.prepared().scenario;
  const RasterTextMetrics metrics;
  const std::vector<MapTrack> tracks = replays.Tracks(runs, 1e9);
  MapStyle style;
  style.title = replays.Title(LastTime(runs));
  const cv::Size map = MapFigure(s, replays.pair().start, replays.pair().goal,
                                 tracks, style, metrics)
                           .size();
  const PanelStyle panel{"", options.text_size};
  // Each panel as its planner's first tick draws it (a laser planner's
  // top-down view and a camera planner's two images want other cells).
  const FrameLayout layout = LayOutFrame(
      options.frame, map, static_cast<int>(runs.size()),
      [&](int i, cv::Size2d cell) {
        return runs[i].ticks.empty() ? 0.0
                                     : PlanningImagesArea(runs[i].ticks.front(),
                                                          cell, panel, metrics);
      });
  map_box_ = layout.map;
  panels_ = layout.panels;
  pixels_per_metre_ =
      MapScaleToFit(s, tracks, style, metrics, layout.map.size());
}

cv::Mat VideoFrames::Frame(size_t t) const {
  RasterCanvas canvas(options_.frame, {255, 255, 255});
  const Scenario& s = replays_.prepared().scenario;
  const double until = t * dt_;
  MapStyle style;
  style.pixels_per_metre = pixels_per_metre_;
  style.title = replays_.Title(std::min(until, LastTime(runs_)));
  const MapFigure map(s, replays_.pair().start, replays_.pair().goal,
                      replays_.Tracks(runs_, until), style,
                      RasterTextMetrics());
  // Centred in its box, which the layout made for its aspect.
  const cv::Size size = map.size();
  OffsetCanvas at(canvas,
                  cv::Point2d(map_box_.x + (map_box_.width - size.width) / 2,
                              map_box_.y + (map_box_.height - size.height) / 2),
                  size);
  map.Draw(at);
  for (size_t i = 0; i < runs_.size(); ++i) {
    const Replay& r = runs_[i];
    if (r.ticks.empty()) {
      continue;
    }
    const size_t k = std::min(t, r.ticks.size() - 1);
    const PanelStyle panel{r.planner + "  t = " + Seconds(k * dt_),
                           options_.text_size};
    DrawPlanningPanel(canvas, panels_[i], r.ticks[k], panel);
  }
  return canvas.image();
}

size_t WriteVideo(const VideoFrames& frames, const VideoOptions& options,
                  const std::string& out) {
  // H.264 (libx264 through OpenCV's FFmpeg backend) plays in browsers and
  // on GitHub, and is several times smaller than MPEG-4 Part 2.
  cv::VideoWriter writer(out, cv::CAP_FFMPEG,
                         cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                         options.fps, options.frame);
  if (!writer.isOpened()) {
    throw InputError(out, "",
                     "cannot open an H.264 video writer (OpenCV's FFmpeg "
                     "backend with libx264)");
  }
  const FrameProgress progress(frames.count(), options.quiet);
  for (size_t t = 0; t < frames.count(); ++t) {
    writer.write(frames.Frame(t));
    progress.Done(t + 1);
  }
  writer.release();
  return frames.count();
}

}  // namespace povbench
