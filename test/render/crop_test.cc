// --crop: a map of the part of the arena its tracks, start and goal are
// in, with 1.5 m of margin, clipped to the arena.
#include <algorithm>

#include <gtest/gtest.h>

#include "render/map_bounds.h"
#include "render/map_render.h"
#include "test/test_support.h"

namespace povbench {
namespace {

Scenario Arena() {
  nlohmann::json j = testing::EmptyArena(40.0, 30.0);
  j["obstacles"] = {// Near the track: drawn. Far from it: outside the crop.
                    {{"shape", "circle"},
                     {"center", {11.0, 13.0}},
                     {"radius", 0.5},
                     {"height", 3},
                     {"class", "tree"}},
                    {{"shape", "circle"},
                     {"center", {35.0, 25.0}},
                     {"radius", 1.0},
                     {"height", 3},
                     {"class", "rock"}}};
  return testing::ScenarioFromJson(j.dump());
}

TEST(Crop, TheCroppedMapIsTheBoundsOfWhatIsDrawnWithItsMargin) {
  const Scenario s = Arena();
  const Eigen::Vector3d start(10.0, 8.0, 0.0);  // Heading +x: 0.8 m tick.
  const Eigen::Vector2d goal(16.0, 14.0);       // Tolerance 0.5 m.
  const MapTrack track{"t",
                       {{10.0, 8.0, 0.0}, {13.0, 9.5, 0.5}, {15.5, 13.5, 1.0}},
                       TrackColour(0)};
  // By hand: x from the start (10) to the goal's ring (16.5), y from the
  // start (8) to the ring (14.5); the end's footprint (0.5 x 0.43 m at
  // 15.5, 13.5) is inside; 1.5 m more on every side.
  const Eigen::AlignedBox2d box =
      DrawnBounds(s, start, goal, {track}, /*margin=*/1.5);
  EXPECT_NEAR(box.min().x(), 8.5, 1e-9);
  EXPECT_NEAR(box.min().y(), 6.5, 1e-9);
  EXPECT_NEAR(box.max().x(), 18.0, 1e-9);
  EXPECT_NEAR(box.max().y(), 16.0, 1e-9);

  MapStyle style;
  style.pixels_per_metre = 20.0;
  style.view = box;
  const cv::Mat map = RenderMap(s, start, goal, {track}, style);
  // 9.5 m x 9.5 m at 20 px/m, 30 px margins; the legend wraps below.
  EXPECT_EQ(map.cols, 190 + 2 * 30);
  EXPECT_GE(map.rows, 190 + 2 * 30);
  // The start is at the crop's offset; the near tree is drawn, at its
  // place in the crop.
  const cv::Point2d sp = MapPixel(s, style, start.head<2>());
  EXPECT_NEAR(sp.x, 30 + (10.0 - 8.5) * 20, 1e-9);
  EXPECT_NEAR(sp.y, 30 + (16.0 - 8.0) * 20, 1e-9);
  EXPECT_EQ(map.at<cv::Vec3b>(cv::Point(sp)), cv::Vec3b(0, 160, 0));
  const auto& tree = ClassById(*FindClassId("tree")).rgb;
  EXPECT_EQ(map.at<cv::Vec3b>(cv::Point(MapPixel(s, style, {11.0, 13.0}))),
            cv::Vec3b(tree[2], tree[1], tree[0]));
  // Nothing of the world outside the box: the margin left of it is white.
  EXPECT_EQ(map.at<cv::Vec3b>(100, 10), cv::Vec3b(255, 255, 255));
}

TEST(Crop, TheBoxStaysInTheArena) {
  const Scenario s = Arena();
  const Eigen::AlignedBox2d box =
      DrawnBounds(s, {0.5, 0.5, 0.0}, {39.5, 29.5}, {});
  EXPECT_EQ(box.min(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(box.max(), Eigen::Vector2d(40.0, 30.0));
}

}  // namespace
}  // namespace povbench
