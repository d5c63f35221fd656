// `povbench render video` writes H.264 (through OpenCV's FFmpeg backend),
// which browsers and GitHub play: ffprobe (Debian's ffmpeg, installed by
// scripts/setup) reads the stream's codec.
#include <cstdio>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace povbench
