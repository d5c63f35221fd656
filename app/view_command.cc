#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "common/input_error.h"
#include "render/label_image.h"
#include "render/laser_render.h"
#include "world/scenario/scenario.h"
#include "world/sensors/camera_renderer.h"
#include "world/sensors/laser_scanner.h"
#include "world/sensors/navigability_mask.h"
#include "world/sim/pairs.h"
#include "world/sim/shortest_path.h"
#include "world/sim/terrain_map.h"
#include "world/sim/world.h"

namespace povbench {

namespace {

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::imwrite(path.string(), image)) {
    throw InputError(path.string(), "", "cannot write image");
  }
}

// The pose of --pose, or the start of --pair K as an episode would begin;
// checked to be free.
Eigen::Vector3d ViewPose(const CliArgs& args, const Scenario& scenario) {
  std::vector<double> pose;
  if (args.Has("pose")) {
    pose = args.Numbers("pose", 3);
  } else {
    const int k = args.Int("pair").value_or(0);
    Scenario some = scenario;
    if (some.pairs.empty()) {
      some.episodes.pairs = std::max(some.episodes.pairs, k + 1);
    }
    const ShortestPathPlanner planner(some, some.robot.InscribedRadius());
    const std::vector<EpisodePair> pairs = MakePairs(some, planner);
    if (k < 0 || k >= static_cast<int>(pairs.size())) {
      args.Fail("--pair", "no pair " + std::to_string(k) +
                              " (the scenario has " +
                              std::to_string(pairs.size()) + ")");
    }
    pose = {pairs[k].start.x(), pairs[k].start.y(), pairs[k].start.z()};
  }
  const Eigen::Vector3d p(pose[0], pose[1], pose[2]);
  bool outside = false;
  const Obstacle* hit = FootprintOverlap(scenario, p, &outside);
  if (outside) {
    args.Fail("--pose", "the robot's footprint leaves the arena");
  }
  if (hit != nullptr) {
    args.Fail("--pose",
              "the robot's footprint overlaps the obstacle at " + hit->source);
  }
  return p;
}

// A panel of legend rows (a swatch and its text) to the right of `image`.
cv::Mat WithLegend(
    const cv::Mat& image,
    const std::vector<std::pair<cv::Scalar, std::string>>& rows) {
  const int panel = 230;
  cv::Mat out(image.rows, image.cols + panel, CV_8UC3,
              cv::Scalar(255, 255, 255));
  image.copyTo(out(cv::Rect(0, 0, image.cols, image.rows)));
  int y = 12;
  for (const auto& [colour, text] : rows) {
    const cv::Rect swatch(image.cols + 10, y, 18, 18);
    cv::rectangle(out, swatch, colour, cv::FILLED);
    cv::rectangle(out, swatch, cv::Scalar(0, 0, 0), 1);
    cv::putText(out, text, {image.cols + 36, y + 14}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += 26;
  }
  return out;
}

// The mask (255 navigable) in two colours with a legend naming them.
cv::Mat MaskPreview(const cv::Mat& mask) {
  cv::Mat colour(mask.size(), CV_8UC3, cv::Scalar(40, 40, 200));
  colour.setTo(cv::Scalar(80, 200, 80), mask);
  return WithLegend(colour, {{cv::Scalar(80, 200, 80), "navigable (255)"},
                             {cv::Scalar(40, 40, 200), "not navigable (0)"}});
}

// Depth in metres colour-mapped (turbo: near red .. far blue), no return
// black, with a scale in metres: a 16-bit PNG looks black in any viewer.
cv::Mat DepthPreview(const cv::Mat& depth_m, double range_m) {
  cv::Mat scaled;
  depth_m.convertTo(scaled, CV_8U, -255.0 / range_m, 255.0);
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), depth_m <= 0.0);
  std::vector<std::pair<cv::Scalar, std::string>> rows;
  for (int k = 0; k <= 4; ++k) {
    const double metres = range_m * k / 4.0;
    cv::Mat one(1, 1, CV_8U, cv::Scalar(255.0 - 255.0 * metres / range_m));
    cv::Mat mapped;
    cv::applyColorMap(one, mapped, cv::COLORMAP_TURBO);
    const cv::Vec3b c = mapped.at<cv::Vec3b>(0, 0);
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f m", metres);
    rows.emplace_back(cv::Scalar(c[0], c[1], c[2]), text);
  }
  rows.emplace_back(cv::Scalar(0, 0, 0), "no return");
  return WithLegend(colour, rows);
}

}  // namespace

const CommandSpec& ViewCommandSpec() {
  static const CommandSpec spec{
      .name = "view",
      .usage = {"view SCENARIO.json (--pose x,y,yaw | --pair K) --out DIR"},
      .summary = "what the camera sees at a pose, or at the start of pair K",
      .details =
          "Writes DIR/labels.png (classes, with a legend), "
          "DIR/mask.png (navigability, 255 navigable, 0 not), "
          "DIR/mask_legend.png (the mask with a legend), "
          "DIR/depth.png (16-bit depth in millimetres, for tools) and "
          "DIR/depth_preview.png (depth colour-mapped, with a scale "
          "in metres).",
      .options = {
          {.name = "pose",
           .value_name = "x,y,yaw",
           .help = "the robot's body origin in metres and its heading in "
                   "radians"},
          {.name = "pair",
           .value_name = "K",
           .help = "the start of the scenario's pair K instead"},
          {.name = "out",
           .value_name = "DIR",
           .help = "the folder to write the images to (required)"},
      }};
  return spec;
}

int RunViewCommand(const std::vector<std::string>& argv) {
  const CliArgs args(ViewCommandSpec(), argv);
  if (args.positional().size() != 1 || args.Has("pose") == args.Has("pair")) {
    args.FailUsage();
  }
  const auto out = args.Value("out");
  if (!out) {
    args.Fail("--out", "is required");
  }
  const Scenario scenario = LoadScenario(args.positional()[0]);
  const Eigen::Vector3d pose = ViewPose(args, scenario);
  const TerrainMap terrain(scenario);
  const World world(scenario, {pose.x(), pose.y(), pose.z()});
  CameraRenderer renderer{scenario.camera};
  CameraFrame frame;
  renderer.Render(world, terrain, &frame);
  const cv::Mat mask = NavigabilityMask(frame.labels, scenario.navigable);
  cv::Mat depth_mm;
  frame.depth.convertTo(depth_mm, CV_16U, 1000.0);

  const std::filesystem::path dir(*out);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw InputError(dir.string(), "", "cannot create directory");
  }
  WritePng(dir / "labels.png",
           WithClassLegend(ColorizeLabels(frame.labels, scenario.classes),
                           frame.labels, scenario.classes));
  WritePng(dir / "mask.png", mask);
  WritePng(dir / "mask_legend.png", MaskPreview(mask));
  WritePng(dir / "depth.png", depth_mm);
  // The laser as the scenario declares it; noise and dropouts from a fixed
  // stream (a view is not an episode).
  LaserScanner laser(scenario.laser);
  LaserScan scan;
  Rng rng(scenario.episodes.seed);
  laser.Scan(world, &rng, &scan);
  WritePng(dir / "laser.png", DrawLaserScan(scan));
  WritePng(dir / "depth_preview.png",
           DepthPreview(frame.depth, scenario.camera.depth_range));
  std::cout << "wrote " << (dir / "labels.png").string() << ", "
            << (dir / "mask.png").string() << ", "
            << (dir / "mask_legend.png").string() << ", "
            << (dir / "depth.png").string() << ", "
            << (dir / "depth_preview.png").string() << ", "
            << (dir / "laser.png").string() << "\n";
  return 0;
}

}  // namespace povbench
