// Renders: the right size, and the expected colours at known places.
#include <gtest/gtest.h>

#include "render/map_render.h"
#include "render/planning_render.h"
#include "test/test_support.h"
#include "world/scenario/semantic_classes.h"

namespace povbench {
namespace {

cv::Vec3b At(const cv::Mat& image, const cv::Point2d& p) {
  return image.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
}

cv::Vec3b ClassBgr(const char* name) {
  const auto& rgb = ClassById(*FindClassId(name)).rgb;
  return {rgb[2], rgb[1], rgb[0]};
}

TEST(Render, MapHasTheSizeAndTheColoursAtKnownPlaces) {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["obstacles"] = {{{"shape", "circle"},
                     {"center", {12.0, 4.0}},
                     {"radius", 0.6},
                     {"height", 3},
                     {"class", "tree"}},
                    {{"shape", "box"},
                     {"center", {6.0, 7.0}},
                     {"size", {1.0, 1.0}},
                     {"height", 0.5},
                     {"class", "rock"}}};
  const Scenario s = testing::ScenarioFromJson(j.dump());
  MapStyle style;
  style.pixels_per_metre = 20;
  style.margin = 30;
  MapTrack track{
      "p", {{2, 2, 0}, {8, 2, 0}, {9, 3, 0.8}}, TrackColour(0), false};
  const cv::Mat map =
      RenderMap(s, {2.0, 2.0, 0.0}, {18.0, 8.0}, {track}, style);
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(map.cols, 20 * 20 + 2 * 30);
  // One legend line more: after the 5 m bar (at 30 + 100 + 50 px) "start"
  // fits, "goal (success radius)" does not within 460 px, and the track
  // follows it on the second line.
  EXPECT_EQ(map.rows, 10 * 20 + 2 * 30 + 20);
  // The start marker is green, the goal's centre red, the obstacles in
  // their class colours, the ground a lightened grass.
  EXPECT_EQ(At(map, MapPixel(s, style, {2.0, 2.0})), cv::Vec3b(0, 160, 0));
  EXPECT_EQ(At(map, MapPixel(s, style, {18.0, 8.0})), cv::Vec3b(0, 0, 220));
  EXPECT_EQ(At(map, MapPixel(s, style, {12.0, 4.0})), ClassBgr("tree"));
  EXPECT_EQ(At(map, MapPixel(s, style, {6.0, 7.0})), ClassBgr("rock"));
  const Rgb track_colour = TrackColour(0);
  EXPECT_EQ(At(map, MapPixel(s, style, {5.0, 2.0})),
            cv::Vec3b(track_colour.b, track_colour.g, track_colour.r));
  const cv::Vec3b ground = At(map, MapPixel(s, style, {15.0, 2.0}));
  EXPECT_GT(ground[1], ground[0]);  // Greenish.
}

TEST(Render, MapDrawsEveryShapeKindInItsClassColour) {
  const Scenario s =
      LoadScenario(testing::SourcePath("test/python/data/every_shape.json"));
  MapStyle style;
  const cv::Mat map = RenderMap(s, {1.0, 1.0, 0.0}, {11.0, 11.0}, {}, style);
  EXPECT_EQ(At(map, MapPixel(s, style, {4.0, 8.0})), ClassBgr("tree"));
  EXPECT_EQ(At(map, MapPixel(s, style, {8.0, 4.0})), ClassBgr("rock"));
  EXPECT_EQ(At(map, MapPixel(s, style, {8.5, 8.7})), ClassBgr("building"));
  EXPECT_EQ(At(map, MapPixel(s, style, {3.0, 3.0})), ClassBgr("person"));
  // Just outside the circle, and in the polygon's notch: ground.
  EXPECT_NE(At(map, MapPixel(s, style, {4.0, 8.7})), ClassBgr("tree"));
  EXPECT_NE(At(map, MapPixel(s, style, {8.0, 9.0})), ClassBgr("building"));
}

TEST(Render, PlanningImageSitsBesideTheLabelView) {
  const CameraModel camera{CameraSpec{}};
  Observation o;
  o.camera = &camera;
  o.mask = cv::Mat(480, 640, CV_8U, cv::Scalar(255));
  cv::Mat labels(480, 640, CV_8U, cv::Scalar(*FindClassId("grass")));
  PlannerTrace trace;
  trace.points.push_back(
      {"hog", TraceFrame::kImage, {100.5, 200.5}, {0, 90, 255}, 6});
  // A body-frame point 3 m ahead projects through the calibration.
  trace.points.push_back(
      {"ahead", TraceFrame::kBody, {3.0, 0.0}, {255, 0, 0}, 4});
  const cv::Mat image = RenderPlanningImage(labels, o, trace);
  EXPECT_EQ(image.cols, 1280);
  // The images, then a legend strip of at least three 20 px rows (hog,
  // ahead and the shading fit the first: four entries a row of 1280 px)
  // and 6 px.
  EXPECT_EQ(image.rows, 480 + 3 * 20 + 6);
  // The legend's first entry is hog's dot, drawn as the trace draws it.
  EXPECT_EQ(image.at<cv::Vec3b>(480 + 10, 8 + 9), cv::Vec3b(255, 90, 0));
  EXPECT_EQ(image.at<cv::Vec3b>(200, 640 + 100), cv::Vec3b(255, 90, 0));
  const auto ahead = camera.ProjectGround({3.0, 0.0});
  EXPECT_EQ(image.at<cv::Vec3b>(static_cast<int>(ahead->y()),
                                640 + static_cast<int>(ahead->x())),
            cv::Vec3b(0, 0, 255));
  EXPECT_EQ(image.at<cv::Vec3b>(300, 300), ClassBgr("grass"));
}

}  // namespace
}  // namespace povbench
