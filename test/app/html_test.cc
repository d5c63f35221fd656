// `povbench html`: the results page, loaded in a real headless browser
// (Debian's chromium, which scripts/setup installs): the tables are there,
// the script ran without a console error, the screenshot is not blank.
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test/app/chromium.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

// The DOM of `page` after its scripts ran and its log; a screenshot at
// 1400 px in `png`.
std::string Chromium(const std::string& page, const std::string& png,
                     std::string* log) {
  const std::string dir = std::filesystem::path(png).parent_path().string();
  std::string shot_log;
  testing::Screenshot("file://" + page, png, dir, &shot_log);
  const std::string dom = testing::DumpDom("file://" + page, dir, log);
  *log = shot_log + *log;
  return dom;
}

TEST(Html, ThePaperReportsPageLoadsInChromiumWithItsTableAndNoError) {
  const std::string dir = testing::TempDir("html");
  const std::string page = dir + "/results.html";
  const auto r = testing::RunPovbench(
      "html " + testing::SourcePath("reports/paper.json") + " --out " + page);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto size = std::filesystem::file_size(page);
  EXPECT_LT(size, 10u * 1024 * 1024);
  const std::string html = testing::ReadText(page);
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
  EXPECT_THAT(dom, HasSubstr("<h3>env"));  // A map's title.
  // The committed report carries its trajectories (trajectory_d2) since
  // scripts/make_results keeps them; one made before has none.
  if (html.find("\"tr\":[") != std::string::npos) {
    EXPECT_THAT(dom, HasSubstr("id=\"replay\""));
  } else {
    EXPECT_THAT(dom, HasSubstr("start and goal only"));
  }
  // Every planner's box plots, the chosen episode's row highlighted.
  EXPECT_THAT(dom, HasSubstr("<h4>Time to goal, s (successful episodes)"));
  EXPECT_THAT(dom, HasSubstr("class=\"fail chosen\""));
  EXPECT_THAT(log, Not(HasSubstr("Uncaught")));
  EXPECT_THAT(log, Not(HasSubstr(":ERROR:CONSOLE")));
  // Its 17 columns and 50 rows of tests fit 1400 px (they did not).
  std::string check_log;
  testing::ExpectFitsTheWindow(testing::DumpDom(
      "file://" + testing::WithLayoutCheck(page, dir), dir, &check_log));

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

// The points of an SVG polyline.
std::vector<cv::Point2d> PolylinePoints(const std::string& points) {
  std::vector<cv::Point2d> out;
  std::istringstream in(points);
  double x, y;
  char comma;
  while (in >> x >> comma >> y) {
    out.emplace_back(x, y);
  }
  return out;
}

// The map of a chosen success, from a run's report and from the same
// report with compact trajectories (`povbench merge
// --compact-trajectories`, what reports/paper.json carries): the chosen
// trajectory (drawn thicker) starts at the start's marker, ends within
// the goal's circle and moves smoothly, so the page decoded the
// trajectory right; both forms draw the very same points.
TEST(Html, ACompactReportReplaysTheSameTrajectories) {
  const std::string dir = testing::TempDir("html-traj");
  const auto run = testing::RunPovbench(
      "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
      " --pairs 1 --planners povnav,dwa-full --trajectories --quiet --out " +
      dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.err;
  ASSERT_EQ(testing::RunPovbench("merge --compact-trajectories --out " + dir +
                                 "/c.json " + dir + "/r.json")
                .status,
            0);
  EXPECT_THAT(testing::ReadText(dir + "/c.json"), HasSubstr("trajectory_d2"));
  const nlohmann::json report =
      nlohmann::json::parse(testing::ReadText(dir + "/r.json"));
  std::string name;
  for (const auto& e : report["episodes"]) {
    if (e["outcome"] == "success") {
      name = "#" + e["scenario"].get<std::string>() + "/" +
             std::to_string(e["pair"].get<int>()) + "/0/" +
             e["planner"].get<std::string>();
      break;
    }
  }
  ASSERT_FALSE(name.empty()) << "no success to draw";
  const std::regex chosen(
      "<polyline points=\"([^\"]*)\" fill=\"none\" stroke=\"[^\"]*\" "
      "stroke-width=\"3\"");
  const std::regex start(
      "<circle cx=\"([-0-9.e]+)\" cy=\"([-0-9.e]+)\" "
      "r=\"6\" fill=\"#00a000\"");
  const std::regex goal(
      "<circle cx=\"([-0-9.e]+)\" cy=\"([-0-9.e]+)\" "
      "r=\"([-0-9.e]+)\" fill=\"none\" stroke=\"#dc0000\"");
  std::vector<std::string> drawn;
  for (const std::string form : {"r", "c"}) {
    const std::string page = dir + "/" + form + ".html";
    ASSERT_EQ(
        testing::RunPovbench("html " + dir + "/" + form + ".json --out " + page)
            .status,
        0);
    std::string log;
    const std::string dom =
        testing::DumpDom("file://" + page + name, dir, &log);
    EXPECT_THAT(dom, HasSubstr("id=\"replay\"")) << log;
    EXPECT_THAT(log, Not(HasSubstr("Uncaught")));
    std::smatch path, s, g;
    ASSERT_TRUE(std::regex_search(dom, path, chosen)) << form << ": " << log;
    ASSERT_TRUE(std::regex_search(dom, s, start));
    ASSERT_TRUE(std::regex_search(dom, g, goal));
    const std::vector<cv::Point2d> p = PolylinePoints(path[1]);
    ASSERT_GT(p.size(), 10u);
    const cv::Point2d start_at(std::stod(s[1]), std::stod(s[2]));
    const cv::Point2d goal_at(std::stod(g[1]), std::stod(g[2]));
    EXPECT_LT(cv::norm(p.front() - start_at), 3.0) << form;
    EXPECT_LT(cv::norm(p.back() - goal_at), std::stod(g[3]) + 0.5) << form;
    for (size_t i = 1; i < p.size(); ++i) {
      ASSERT_LT(cv::norm(p[i] - p[i - 1]), 5.0) << form << " sample " << i;
    }
    drawn.push_back(path[1]);
  }
  EXPECT_EQ(drawn[0], drawn[1]);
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
