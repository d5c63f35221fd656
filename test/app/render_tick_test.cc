// `povbench render tick` draws the asked-for control tick of an episode it
// runs again; past the episode's end it draws the last tick and says so
// (it once drew tick 0).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_support.h"

namespace povbench {
namespace {

std::string Bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(RenderTick, PastTheEndDrawsTheLastTick) {
  const std::string dir = testing::TempDir("render_tick");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
      " --pairs 1 --planners dwa-full --quiet --out " + dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  auto render = [&](int tick, const std::string& png) {
    return testing::RunPovbench(
        "render tick " + dir + "/r.json --episode env1:0:dwa-full --tick " +
        std::to_string(tick) + " --out " + dir + "/" + png);
  };
  const auto past = render(100000, "past.png");
  ASSERT_EQ(past.status, 0) << past.err;
  EXPECT_THAT(past.err, ::testing::HasSubstr("past the episode's end"));
  // "wrote DIR/past.png (tick N)": N is the episode's last tick.
  const size_t at = past.out.find("(tick ");
  ASSERT_NE(at, std::string::npos) << past.out;
  const int last = std::stoi(past.out.substr(at + 6));
  EXPECT_GT(last, 10);
  const auto exact = render(last, "last.png");
  ASSERT_EQ(exact.status, 0) << exact.err;
  EXPECT_THAT(exact.err, ::testing::Not(::testing::HasSubstr("past")));
  EXPECT_THAT(exact.out, ::testing::HasSubstr("(tick " + std::to_string(last)));
  const auto first = render(0, "first.png");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(Bytes(dir + "/past.png"), Bytes(dir + "/last.png"));
  EXPECT_NE(Bytes(dir + "/past.png"), Bytes(dir + "/first.png"));
  // One tick more than the last is past the end too.
  const auto next = render(last + 1, "next.png");
  ASSERT_EQ(next.status, 0) << next.err;
  EXPECT_THAT(next.err, ::testing::HasSubstr("past the episode's end"));
}

}  // namespace
}  // namespace povbench
