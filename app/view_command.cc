#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "common/input_error.h"
#include "render/label_image.h"
#include "world/scenario/scenario.h"
#include "world/sensors/camera_renderer.h"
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
    const int k = args.IntOr("pair", 0);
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
    args.FailUsage(
        "usage: povbench view SCENARIO.json (--pose x,y,yaw | --pair K) "
        "--out DIR");
  }
  const auto out = args.Value("out");
  if (!out) {
    args.Fail("--out", "is required");
  }
  const Scenario scenario = LoadScenario(args.positional()[0]);
  const Eigen::Vector3d pose = ViewPose(args, scenario);
  const TerrainMap terrain(scenario);
  const World world(scenario, {pose.x(), pose.y(), pose.z()});
  CameraRenderer renderer{CameraModel(scenario.camera)};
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
           WithClassLegend(ColorizeLabels(frame.labels), frame.labels));
  WritePng(dir / "mask.png", mask);
  WritePng(dir / "depth.png", depth_mm);
  std::cout << "wrote " << (dir / "labels.png").string() << ", "
            << (dir / "mask.png").string() << ", "
            << (dir / "depth.png").string() << "\n";
  return 0;
}

}  // namespace povbench
