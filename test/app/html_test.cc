// `povbench html`: the results page, loaded in a real headless browser
// (Debian's chromium, which scripts/setup installs): the tables are there,
// the script ran without a console error, the screenshot is not blank.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs headless Chromium on `page`: the DOM after the scripts ran, and
// its log (console messages included) in *log; a screenshot in `png`.
std::string Chromium(const std::string& page, const std::string& png,
                     std::string* log) {
  const std::string dir = std::filesystem::path(png).parent_path().string();
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-extensions --user-data-dir=" +
      dir + "/profile --enable-logging=stderr --v=0 ";
  const std::string url = "file://" + page;
  std::system(("chromium" + flags + "--window-size=1400,1100 --screenshot=" +
               png + " " + url + " >/dev/null 2>" + dir + "/shot.log")
                  .c_str());
  std::system(("chromium" + flags + "--dump-dom " + url + " >" + dir +
               "/dom.html 2>" + dir + "/dom.log")
                  .c_str());
  *log = ReadText(dir + "/shot.log") + ReadText(dir + "/dom.log");
  return ReadText(dir + "/dom.html");
}

TEST(Html, ThePaperReportsPageLoadsInChromiumWithItsTableAndNoError) {
  const std::string dir = testing::TempDir("html");
  const std::string page = dir + "/results.html";
  const auto r = testing::RunPovbench(
      "html " + testing::SourcePath("reports/paper.json") + " --out " + page);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto size = std::filesystem::file_size(page);
  EXPECT_LT(size, 10u * 1024 * 1024);
  const std::string html = ReadText(page);
  // Self-contained: no script, style or image from elsewhere.
  EXPECT_THAT(html, Not(HasSubstr("<script src")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));
  EXPECT_THAT(html, Not(HasSubstr("src=\"http")));

  std::string log;
  const std::string dom = Chromium(page, dir + "/shot.png", &log);
  // The script ran to its end (it marks the body), listed the 500
  // episodes and opened the first failure's map.
  EXPECT_THAT(dom, HasSubstr("data-ready=\"1\"")) << log;
  EXPECT_THAT(dom, HasSubstr("<table class=\"sortable\">"));
  EXPECT_THAT(dom, HasSubstr("title=\"sort\">Success [95% CI]</th>"));
  EXPECT_THAT(dom, HasSubstr("Paired tests"));
  EXPECT_THAT(dom, HasSubstr("<h3>env"));              // A map's title.
  EXPECT_THAT(dom, HasSubstr("start and goal only"));  // No trajectories.
  EXPECT_THAT(log, Not(HasSubstr("Uncaught")));
  EXPECT_THAT(log, Not(HasSubstr(":ERROR:CONSOLE")));

  // Not blank: the screenshot has text, tables and figures, many colours.
  const cv::Mat shot = cv::imread(dir + "/shot.png");
  ASSERT_FALSE(shot.empty()) << log;
  cv::Mat grey;
  cv::cvtColor(shot, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 20.0);
  EXPECT_LT(cv::countNonZero(grey > 250), grey.total() * 0.95);
}

TEST(Html, ARunWithTrajectoriesGetsAReplaySlider) {
  const std::string dir = testing::TempDir("html-traj");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
      " --pairs 1 --planners povnav,dwa-full --trajectories --quiet --out " +
      dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = dir + "/r.html";
  ASSERT_EQ(
      testing::RunPovbench("html " + dir + "/r.json --out " + page).status, 0);
  std::string log;
  const std::string dom = Chromium(page, dir + "/shot.png", &log);
  EXPECT_THAT(dom, HasSubstr("id=\"replay\"")) << log;
  EXPECT_THAT(dom, HasSubstr("<polyline"));
  EXPECT_THAT(log, Not(HasSubstr("Uncaught")));
}

// Every shape kind reaches the page as discs and polygons
// (context.scenarios' `draw`), each in its class colour.
TEST(Html, TheMapDrawsEveryShapeKindFromItsDrawing) {
  const std::string dir = testing::TempDir("html-shapes");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/python/data/every_shape.json") +
      " --planners dwa-full --trajectories --quiet --out " + dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string page = dir + "/r.html";
  ASSERT_EQ(
      testing::RunPovbench("html " + dir + "/r.json --out " + page).status, 0);
  std::string log;
  const std::string dom = Chromium(page, dir + "/shot.png", &log);
  EXPECT_THAT(dom, HasSubstr("data-ready=\"1\"")) << log;
  // Tree (a circle) and person (a moving circle) as discs, rock (a box)
  // and building (a polygon) as polygons; the person's path dashed.
  EXPECT_THAT(dom, ContainsRegex("<circle [^>]*fill=\"rgb\\(100,60,25\\)\""));
  EXPECT_THAT(dom, ContainsRegex("<circle [^>]*fill=\"rgb\\(240,30,180\\)\""));
  EXPECT_THAT(dom, ContainsRegex("<polygon [^>]*fill=\"rgb\\(85,75,110\\)\""));
  EXPECT_THAT(dom, ContainsRegex("<polygon [^>]*fill=\"rgb\\(190,80,60\\)\""));
  EXPECT_THAT(dom, HasSubstr("stroke-dasharray=\"4 3\""));
  EXPECT_THAT(log, Not(HasSubstr("Uncaught")));
}

}  // namespace
}  // namespace povbench
