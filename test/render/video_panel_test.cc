// A video's pieces: the panel of a planner without a camera shows what it
// was given (never a dark box), and the frame's layout fills the frame,
// sharing it between the map and the panels.
#include <cmath>

#include <gtest/gtest.h>

#include "render/frame_layout.h"
#include "render/planning_render.h"

namespace povbench {
namespace {

// A laser planner's observation (nav-stack's): no image, a scan whose
// beams all return at 2 m.
TEST(VideoPanel, ALaserPlannersPanelShowsItsScanTopDown) {
  LaserScan scan;
  scan.spec.beams = 271;  // One a degree over 270.
  scan.ranges.assign(271, 2.0f);
  Observation obs;
  obs.scan = &scan;
  obs.goal_body = {0.0, -5.0};  // To the right, away from the checks.
  const cv::Mat panel = RenderPlanningImage(cv::Mat(), obs, PlannerTrace());
  // The images' place (a legend strip below): 1280 x 480.
  ASSERT_EQ(panel.cols, 1280);
  const cv::Mat images = panel(cv::Rect(0, 0, 1280, 480));
  // Not one colour: the background is crossed by 271 beams.
  cv::Scalar mean, stddev;
  cv::meanStdDev(images, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0);
  EXPECT_GT(cv::countNonZero(images.reshape(1) > 60), 10000);
  // The robot at 80 % of the height, 6 m ahead in the rest: 64 px/m. The
  // return straight ahead is 2 m beyond the sensor, mounted 0.12 m ahead.
  const double k = 0.8 * 480 / 6.0;
  const cv::Point ahead(640, static_cast<int>(std::lround(384 - 2.12 * k)));
  EXPECT_EQ(images.at<cv::Vec3b>(ahead), cv::Vec3b(50, 60, 230));
  // The return to the left (+y, beam 225 at +90 degrees) is left of the
  // robot, at its height.
  const cv::Point left(static_cast<int>(std::lround(640 - 2.0 * k)),
                       static_cast<int>(std::lround(384 - 0.12 * k)));
  EXPECT_EQ(images.at<cv::Vec3b>(left), cv::Vec3b(50, 60, 230));
}

// A full-knowledge planner's (dwa-full's): the obstacles it is given.
TEST(VideoPanel, AFullKnowledgePlannersPanelShowsItsObstacles) {
  const std::vector<Shape> obstacles = {Shape::MakeCircle({3.0, -1.0}, 0.5)};
  Observation obs;
  obs.reference_obstacles = &obstacles;
  const cv::Mat panel = RenderPlanningImage(cv::Mat(), obs, PlannerTrace());
  const double k = 0.8 * 480 / 6.0;
  // 3 m ahead, 1 m to the right.
  const cv::Point at(static_cast<int>(std::lround(640 + 1.0 * k)),
                     static_cast<int>(std::lround(384 - 3.0 * k)));
  EXPECT_EQ(panel.at<cv::Vec3b>(at), cv::Vec3b(90, 120, 150));
}

TEST(VideoPanel, TheLayoutTilesTheFrameAndGivesThePanelsTheirShare) {
  const cv::Size frame(1920, 1080);
  const cv::Rect all(cv::Point(), frame);
  // A panel's pictures: two 4:3 images side by side, fitted.
  const auto shown = [](int, cv::Size2d cell) {
    const double k = std::min(cell.width / 1280.0, cell.height / 480.0);
    return k * k * 1280.0 * 480.0;
  };
  for (int n = 1; n <= 6; ++n) {
    const FrameLayout layout = LayOutFrame(frame, {660, 700}, n, shown);
    ASSERT_EQ(layout.panels.size(), static_cast<size_t>(n));
    EXPECT_EQ(layout.map & all, layout.map);
    double cells = 0.0;
    for (size_t i = 0; i < layout.panels.size(); ++i) {
      EXPECT_EQ(layout.panels[i] & all, layout.panels[i]) << n;
      EXPECT_TRUE((layout.panels[i] & layout.map).empty()) << n;
      for (size_t j = i + 1; j < layout.panels.size(); ++j) {
        EXPECT_TRUE((layout.panels[i] & layout.panels[j]).empty()) << n;
      }
      cells += layout.panels[i].area();
    }
    // The cells tile everything right of the map: no empty part.
    EXPECT_EQ(cells, (frame.width - layout.map.width) * frame.height) << n;
    // The map keeps its aspect, and is neither all nor nothing.
    EXPECT_NEAR(static_cast<double>(layout.map.width) / layout.map.height,
                660.0 / 700.0, 0.01)
        << n;
    EXPECT_GT(layout.map.width, 0.15 * frame.width) << n;
    EXPECT_LT(layout.map.width, 0.86 * frame.width) << n;
  }
  // One panel of 1280 x 480 beside a map of 660 x 700 in 1920 x 1080: the
  // product of their areas, w^2 (700/660) (1920 - w)^2 (480/1280) while
  // both are width-bound, is largest at w = 960, the halves.
  const FrameLayout one = LayOutFrame(frame, {660, 700}, 1, shown);
  EXPECT_NEAR(one.map.width, 960, 20);
}

}  // namespace
}  // namespace povbench
