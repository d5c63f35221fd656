// `povbench render video` writes H.264 (through OpenCV's FFmpeg backend),
// which browsers and GitHub play: ffprobe (Debian's ffmpeg, installed by
// scripts/setup) reads the stream's codec. Frames are 1920 x 1080 with a
// panel for every planner, the camera-less one's too; progress on stderr
// unless --quiet.
#include <cstdio>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

std::string Output(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[256];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe)) {
    out += buffer;
  }
  if (pipe != nullptr) {
    ::pclose(pipe);
  }
  return out;
}

using ::testing::HasSubstr;
using ::testing::Not;

TEST(Video, AnEpisodeVideoIsH264InYuv420) {
  const std::string dir = testing::TempDir("video");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
      " --pairs 1 --planners dwa-full --quiet --out " + dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string video = dir + "/env1-0.mp4";
  const auto render = testing::RunPovbench(
      "render video " + dir + "/r.json --episode env1:0 --out " + video);
  ASSERT_EQ(render.status, 0) << render.err;
  const std::string probe = Output(
      "ffprobe -v error -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt -of default=noprint_wrappers=1 " +
      video);
  EXPECT_THAT(probe, ::testing::HasSubstr("codec_name=h264"));
  EXPECT_THAT(probe, ::testing::HasSubstr("pix_fmt=yuv420p"));
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
}

// dwa-full has no camera: its panel is a top-down view, not a dark box.
// With one planner the map and its panel fill the frame's width.
TEST(Video, ACameraLessPlannersPanelIsDrawnAndProgressIsShown) {
  const std::string dir = testing::TempDir("video-panel");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
      " --pairs 1 --planners dwa-full --quiet --out " + dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string video = dir + "/v.mp4";
  const auto render = testing::RunPovbench(
      "render video " + dir + "/r.json --episode env1:0 --out " + video);
  ASSERT_EQ(render.status, 0) << render.err;
  // "wrote FILE (N frames)"; stderr counted them: "frame N/N" last.
  const size_t at = render.out.find(" (");
  ASSERT_NE(at, std::string::npos) << render.out;
  const int frames = std::stoi(render.out.substr(at + 2));
  EXPECT_THAT(render.err, HasSubstr("replaying dwa-full (1/1)"));
  EXPECT_THAT(render.err, HasSubstr("frame " + std::to_string(frames) + "/" +
                                    std::to_string(frames)));

  cv::VideoCapture capture(video);
  ASSERT_TRUE(capture.isOpened());
  cv::Mat frame;
  ASSERT_TRUE(capture.read(frame));
  EXPECT_EQ(frame.size(), cv::Size(1920, 1080));
  // The right third is the panel's: many shades (the view's obstacles,
  // arcs, footprint, the legend's text), not one dark colour.
  const cv::Mat panel = frame(cv::Rect(1280, 0, 640, 1080));
  cv::Mat grey;
  cv::cvtColor(panel, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 8.0);
  EXPECT_GT(cv::countNonZero(grey > 100), 2000);
  // No empty half: little of the frame is the white of no picture.
  cv::Mat white;
  cv::inRange(frame, cv::Scalar(250, 250, 250), cv::Scalar(255, 255, 255),
              white);
  EXPECT_LT(cv::countNonZero(white), frame.total() / 4);

  const auto quiet = testing::RunPovbench("render video " + dir +
                                          "/r.json --episode env1:0 --quiet "
                                          "--out " +
                                          dir + "/q.mp4");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_THAT(quiet.err, Not(HasSubstr("frame")));
}

}  // namespace
}  // namespace povbench
