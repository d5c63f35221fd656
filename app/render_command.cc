#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/plugins.h"
#include "app/python_planners.h"
#include "app/render_replay.h"
#include "app/render_video.h"
#include "common/input_error.h"
#include "render/figure.h"
#include "render/map_bounds.h"
#include "render/map_render.h"
#include "render/offset_canvas.h"
#include "render/planning_panel.h"
#include "world/sim/shortest_path.h"

namespace povbench {

namespace {

constexpr int kMapPixelsPerMetre = 20;

// Refuses an --out that cannot be written before any episode is replayed:
// a directory, or an extension no writer knows (for a video, one of the
// containers OpenCV's FFmpeg backend writes H.264 into).
void CheckOut(const CliArgs& args, const std::string& out, bool video) {
  std::error_code error;
  if (std::filesystem::is_directory(out, error)) {
    args.Fail("--out", out + " is a directory; give a file name");
  }
  const std::string ext = std::filesystem::path(out).extension().string();
  const bool known =
      video ? (ext == ".mp4" || ext == ".avi" || ext == ".mkv" || ext == ".mov")
            : FigureFormatOf(out).has_value();
  if (!known) {
    args.Fail("--out", "cannot write \"" + ext + "\" files; use " +
                           (video ? std::string(".mp4, .avi, .mkv or .mov")
                                  : FigureExtensions()));
  }
}

// Draws a figure of `size` in the format --out names and writes it.
void WriteFigure(const std::string& out, cv::Size size,
                 const std::function<void(Canvas&)>& draw) {
  std::string bytes;
  try {
    bytes = DrawFigure(*FigureFormatOf(out), size, draw);
  } catch (const std::runtime_error& e) {
    throw InputError(out, "",
                     std::string("cannot draw the figure: ") + e.what());
  }
  const std::filesystem::path p(out);
  std::error_code error;
  if (p.has_parent_path()) {
    std::filesystem::create_directories(p.parent_path(), error);
  }
  std::ofstream file(out, std::ios::binary);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.close();
  if (!file) {
    throw InputError(out, "", "cannot write the file");
  }
}

void WriteMap(const std::string& out, const Scenario& scenario,
              const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
              const std::vector<MapTrack>& tracks, const MapStyle& style) {
  const auto metrics = FigureTextMetrics(*FigureFormatOf(out));
  const MapFigure map(scenario, start, goal, tracks, style, *metrics);
  WriteFigure(out, map.size(), [&](Canvas& canvas) { map.Draw(canvas); });
}

// --scale and --crop: the map's style.
MapStyle MapStyleOf(const CliArgs& args, const Scenario& scenario,
                    const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
                    const std::vector<MapTrack>& tracks) {
  MapStyle style;
  style.pixels_per_metre = args.Int("scale").value_or(kMapPixelsPerMetre);
  if (args.Has("crop")) {
    style.view = DrawnBounds(scenario, start, goal, tracks);
  }
  return style;
}

int RenderScenario(const CliArgs& args, const std::string& out) {
  const Scenario scenario = LoadScenario(args.positional()[1]);
  Eigen::Vector3d start(0, 0, 0);
  Eigen::Vector2d goal(0, 0);
  if (args.Has("crop") && !args.Has("pair")) {
    args.Fail("--crop",
              "needs --pair for a scenario (the start and goal are "
              "what it crops to)");
  }
  if (args.Has("pair")) {
    Scenario some = scenario;
    const int k = *args.Int("pair");
    some.episodes.pairs = std::max(some.episodes.pairs, k + 1);
    const auto pairs = MakePairs(
        some, ShortestPathPlanner(some, some.robot.InscribedRadius()));
    if (k < 0 || k >= static_cast<int>(pairs.size())) {
      args.Fail("--pair", "no pair " + std::to_string(k));
    }
    start = pairs[k].start;
    goal = pairs[k].goal;
  }
  MapStyle style = MapStyleOf(args, scenario, start, goal, {});
  style.title =
      scenario.name +
      (args.Has("pair") ? ", pair " + *args.Value("pair") : std::string());
  WriteMap(out, scenario, start, goal, {}, style);
  return 0;
}

int RenderMapOf(const CliArgs& args, const EpisodeReplays& replays,
                const std::string& out) {
  std::vector<Replay> runs;
  double last = 0.0;
  for (const PlannerVariant* v : replays.Planners(args)) {
    runs.push_back(replays.Run(*v, false, -1));
    last = std::max(last, runs.back().result.time_s);
  }
  const Scenario& s = replays.prepared().scenario;
  const std::vector<MapTrack> tracks = replays.Tracks(runs, 1e9);
  MapStyle style =
      MapStyleOf(args, s, replays.pair().start, replays.pair().goal, tracks);
  style.title = replays.Title(last);
  WriteMap(out, s, replays.pair().start, replays.pair().goal, tracks, style);
  std::cout << "wrote " << out << "\n";
  return 0;
}

// A tick's figure: the map of the episode so far (the footprint where the
// robot is) beside the tick's planning panel.
int RenderTick(const CliArgs& args, const EpisodeReplays& replays,
               const std::string& out) {
  const int tick = args.GetInt("tick");
  std::vector<Replay> runs = {
      replays.Run(*replays.Planners(args).front(), false, tick)};
  const Replay& replay = runs.front();
  if (!replay.tick) {
    throw InputError(out, "", "the episode has no tick to draw");
  }
  const Scenario& s = replays.prepared().scenario;
  const std::vector<MapTrack> tracks = replays.Tracks(runs, replay.tick_time);
  MapStyle style =
      MapStyleOf(args, s, replays.pair().start, replays.pair().goal, tracks);
  style.title = replays.Title(replay.tick_time);
  const auto metrics = FigureTextMetrics(*FigureFormatOf(out));
  const MapFigure map(s, replays.pair().start, replays.pair().goal, tracks,
                      style, *metrics);
  // The panel as tall as the map when the map is the taller (its images
  // and text scaled alike), at its natural size otherwise.
  PanelStyle panel{replay.planner + "  t = " + Seconds(replay.tick_time)};
  const cv::Size natural = PlanningPanelSize(*replay.tick, panel, *metrics);
  const double r =
      std::max(1.0, static_cast<double>(map.size().height) / natural.height);
  panel.text_size *= r;
  const cv::Rect2d where(map.size().width, 0, std::round(natural.width * r),
                         std::round(natural.height * r));
  const cv::Size size(
      map.size().width + static_cast<int>(where.width),
      std::max(map.size().height, static_cast<int>(where.height)));
  WriteFigure(out, size, [&](Canvas& canvas) {
    map.Draw(canvas);
    DrawPlanningPanel(canvas, where, *replay.tick, panel);
  });
  if (replay.tick_drawn < tick) {
    std::cerr << "povbench render: --tick " << tick
              << " is past the episode's end; drew its last tick, "
              << replay.tick_drawn << "\n";
  }
  std::cout << "wrote " << out << " (tick " << replay.tick_drawn << ")\n";
  return 0;
}

int RenderVideo(const CliArgs& args, const EpisodeReplays& replays,
                const std::string& out) {
  for (const char* option : {"scale", "crop"}) {
    if (args.Has(option)) {
      args.Fail(std::string("--") + option,
                "not for video (its map fills its part of the 1920 x 1080 "
                "frame); use it with map, tick or scenario");
    }
  }
  VideoOptions options;
  options.quiet = args.Has("quiet");
  const double rate = replays.prepared().scenario.robot.control_rate;
  options.fps = args.Int("fps").value_or(static_cast<int>(std::lround(rate)));
  if (options.fps <= 0) {
    args.Fail("--fps", "must be > 0");
  }
  std::vector<Replay> runs;
  const auto planners = replays.Planners(args);
  for (size_t i = 0; i < planners.size(); ++i) {
    if (!options.quiet) {
      std::cerr << "povbench render: replaying " << planners[i]->name << " ("
                << i + 1 << "/" << planners.size() << ")\n";
    }
    runs.push_back(replays.Run(*planners[i], true, -1));
  }
  const VideoFrames frames(replays, runs, options);
  const size_t written = WriteVideo(frames, options, out);
  std::cout << "wrote " << out << " (" << written << " frames)\n";
  return 0;
}

}  // namespace

const CommandSpec& RenderCommandSpec() {
  static const CommandSpec spec{
      .name = "render",
      .usage =
          {"render map R.json --episode SCENARIO:PAIR [--planners A,B] "
           "[--crop] --out FILE.png|.svg|.pdf",
           "render tick R.json --episode SCENARIO:PAIR:PLANNER --tick T "
           "[--crop] --out FILE.png|.svg|.pdf",
           "render video R.json --episode SCENARIO:PAIR [--planners A,B] "
           "--out FILE.mp4",
           "render scenario SCENARIO.json [--pair K] --out FILE.png|.svg|.pdf"},
      .summary =
          "top-down maps with trajectories, the planning image of a "
          "tick, episode videos (H.264), a scenario's map; PNG, JPEG, SVG "
          "or PDF",
      .details =
          "Episodes are run again from the report's echo of its suite (runs "
          "are deterministic), so a failed episode renders straight from "
          "the report line that names it (SCENARIO:PAIR:PLANNER); a warning "
          "says when a replay ends otherwise than the report. The --out "
          "extension picks the format: .png and .jpg are raster, .svg and "
          ".pdf vector (shapes, trajectories, legends and text; camera "
          "images embedded as raster; one pixel is one PDF point). A tick "
          "is drawn beside the map of the episode so far. A video's frames "
          "are 1920 x 1080: the map and every planner's panel (a planner "
          "without a camera shows a top-down view of its laser scan or "
          "the obstacles it was given).",
      .options = {
          {.name = "episode",
           .value_name = "SCENARIO:PAIR[:PLANNER]",
           .help = "the episode (map, tick, video; the planner is required "
                   "for tick)"},
          {.name = "out",
           .value_name = "FILE",
           .help = "the picture (.png, .jpg, .svg, .pdf) or video (.mp4, "
                   ".avi, .mkv, .mov) to write (required)"},
          {.name = "planners",
           .value_name = "A,B",
           .default_text = "every variant of the report",
           .help = "the planners drawn (map, video)"},
          {.name = "tick",
           .value_name = "T",
           .default_value = "0",
           .help = "the control tick drawn (tick); past the end, the last"},
          {.name = "repeat",
           .value_name = "R",
           .default_value = "0",
           .help = "the trial of the pair (reports with repeats)"},
          {.name = "scale",
           .value_name = "PX",
           .default_text = std::to_string(kMapPixelsPerMetre),
           .help = "pixels per metre of the map (map, tick, scenario; a "
                   "video's map fills its part of the frame); text and "
                   "lines grow with it"},
          {.name = "crop",
           .takes_value = false,
           .help = "draw only the part of the arena around the "
                   "trajectories, the start and the goal, with 1.5 m of "
                   "margin (map, tick; scenario with --pair)"},
          {.name = "fps",
           .value_name = "N",
           .default_text = "the control rate, 10: real time",
           .help = "video frames per second (one frame per tick)"},
          {.name = "pair",
           .value_name = "K",
           .default_text = "none: no start or goal",
           .help = "the pair whose start and goal are drawn (scenario)"},
          {.name = "quiet",
           .takes_value = false,
           .help = "no progress on stderr (video)"},
          PluginOption(),
          PythonOption(),
      }};
  return spec;
}

int RunRenderCommand(const std::vector<std::string>& argv) {
  const CliArgs args(RenderCommandSpec(), argv);
  if (args.positional().size() != 2 || !args.Has("out")) {
    args.FailUsage();
  }
  const std::string what = args.positional()[0];
  const std::string out = *args.Value("out");
  if (what != "map" && what != "tick" && what != "video" &&
      what != "scenario") {
    args.FailUsage("unknown render \"" + what +
                   "\" (known: map, tick, video, scenario)");
  }
  CheckOut(args, out, what == "video");
  if (args.GetInt("tick") < 0) {
    args.Fail("--tick", "must be >= 0");
  }
  if (args.Int("scale").value_or(1) <= 0) {
    args.Fail("--scale", "must be > 0");
  }
  if (what == "scenario") {
    return RenderScenario(args, out);
  }
  EpisodeReplays replays(args, args.positional()[1]);
  replays.Select(ParseEpisode(args, what == "tick"));
  if (what == "map") {
    return RenderMapOf(args, replays, out);
  }
  if (what == "tick") {
    return RenderTick(args, replays, out);
  }
  return RenderVideo(args, replays, out);
}

}  // namespace povbench
