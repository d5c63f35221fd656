#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/plugins.h"
#include "app/python_planners.h"
#include "common/input_error.h"
#include "engine/prepared_scenario.h"
#include "engine/report_replay.h"
#include "render/label_image.h"
#include "render/map_render.h"
#include "render/planning_render.h"
#include "report/report.h"
#include "world/sim/shortest_path.h"

namespace povbench {

namespace {

// The map's scale unless --scale says otherwise: a video's frame holds the
// map beside the planners' images, so its map is drawn smaller.
constexpr int kMapPixelsPerMetre = 20;
constexpr int kVideoPixelsPerMetre = 16;

struct EpisodeRef {
  std::string scenario;
  int pair = 0;
  std::string planner;  // Empty: every planner.
  int repeat = 0;       // The trial of the pair (--repeat).
};

EpisodeRef ParseEpisode(const CliArgs& args, bool need_planner) {
  const auto text = args.Value("episode");
  if (!text) {
    args.Fail(
        "--episode",
        "is required (SCENARIO:PAIR[:PLANNER], as a report line names it)");
  }
  std::vector<std::string> parts;
  std::stringstream in(*text);
  std::string part;
  while (std::getline(in, part, ':')) {
    parts.push_back(part);
  }
  EpisodeRef ref;
  if (parts.size() < 2 || parts.size() > 3 ||
      (need_planner && parts.size() != 3)) {
    args.Fail("--episode", std::string("expected SCENARIO:PAIR") +
                               (need_planner ? ":PLANNER" : "[:PLANNER]") +
                               ", got \"" + *text + "\"");
  }
  ref.scenario = parts[0];
  char* end = nullptr;
  ref.pair = static_cast<int>(std::strtol(parts[1].c_str(), &end, 10));
  if (parts[1].empty() || *end != '\0') {
    args.Fail("--episode",
              "the pair must be a number, got \"" + parts[1] + "\"");
  }
  if (parts.size() == 3) {
    ref.planner = parts[2];
  }
  ref.repeat = args.GetInt("repeat");
  return ref;
}

// One planner's episode, run again, with what a render needs of it.
struct Replay {
  std::string planner;
  EpisodeResult result;
  std::vector<std::vector<uchar>> ticks;  // Encoded planning composites.
  cv::Mat tick_image;                     // The asked-for tick, full size.
  int tick_drawn = -1;                    // Which tick tick_image is.
};

// Draws the episodes of one pair of a report, run again (ReportReplay).
class Renderer {
 public:
  Renderer(const CliArgs& args, const std::string& report_file)
      : report_file_(report_file),
        registry_(
            RegistryWithPlugins(args, {}, PythonSpecsOfReport(report_file))) {}

  // Prepares the scenario of `ref` and checks the pair exists.
  void Select(const EpisodeRef& ref) {
    ref_ = ref;
    replay_.emplace(ReadReport(report_file_), report_file_, registry_,
                    ref.scenario, ref.pair, ref.repeat);
  }

  std::vector<const PlannerVariant*> Planners(const CliArgs& args) const {
    return replay_->Variants(ref_.planner.empty()
                                 ? args.List("planners")
                                 : std::vector<std::string>{ref_.planner},
                             "--planners");
  }

  // Runs the episode of `variant` again; records the ticks' planning
  // images when `record_ticks`, and tick `wanted` in full.
  Replay Run(const PlannerVariant& variant, bool record_ticks,
             int wanted) const {
    Replay replay;
    replay.planner = variant.name;
    TickCallback on_tick;
    if (record_ticks || wanted >= 0) {
      on_tick = [&](const TickView& t) {
        // Every tick up to the wanted one is drawn, so that an episode
        // that ends before it leaves its last tick (not its first).
        const bool keep = record_ticks || (wanted >= 0 && t.tick <= wanted);
        if (keep) {
          Draw(variant.name, t, record_ticks, wanted, &replay);
        }
      };
    }
    replay.result = replay_->Run(variant, on_tick);
    WarnIfDifferent(replay.result);
    return replay;
  }

  cv::Mat Map(const std::vector<Replay>& replays, double until_s,
              double pixels_per_metre) const {
    std::vector<MapTrack> tracks;
    for (size_t i = 0; i < replays.size(); ++i) {
      MapTrack t;
      const EpisodeResult& r = replays[i].result;
      t.label = replays[i].planner + " (" + OutcomeName(r.outcome) + ")";
      t.colour = TrackColour(static_cast<int>(i));
      t.failed = !r.success() && until_s >= r.time_s;
      for (const TrajectorySample& s : r.trajectory) {
        if (s.t <= until_s) {
          t.poses.emplace_back(s.x, s.y, s.yaw);
        }
      }
      tracks.push_back(std::move(t));
    }
    MapStyle style;
    style.pixels_per_metre = pixels_per_metre;
    style.title = ref_.scenario + ", pair " + std::to_string(ref_.pair) +
                  (ref_.repeat > 0 ? ", trial " + std::to_string(ref_.repeat)
                                   : std::string()) +
                  "  (t <= " + Seconds(std::min(until_s, LastTime(replays))) +
                  ")";
    const EpisodePair& p = replay_->pair();
    return RenderMap(replay_->prepared().scenario, p.start, p.goal, tracks,
                     style);
  }

  const PreparedScenario& prepared() const { return replay_->prepared(); }

 private:
  static double LastTime(const std::vector<Replay>& replays) {
    double t = 0.0;
    for (const Replay& r : replays) {
      t = std::max(t, r.result.time_s);
    }
    return t;
  }

  static std::string Seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f s", t);
    return text;
  }

  // The planning image of tick `t`, titled, as tick_image (the wanted tick
  // or the last before it) and, when recording, in the list of ticks.
  static void Draw(const std::string& name, const TickView& t,
                   bool record_ticks, int wanted, Replay* replay) {
    cv::Mat image = RenderPlanningImage(t.frame ? t.frame->labels : cv::Mat(),
                                        *t.observation, *t.trace);
    // Top left of the camera's label view (the legend is below).
    cv::putText(image, name + "  t = " + Seconds(t.time), {8, 22},
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3,
                cv::LINE_AA);
    cv::putText(image, name + "  t = " + Seconds(t.time), {8, 22},
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
    if (t.tick <= wanted || wanted < 0) {
      replay->tick_image = image;
      replay->tick_drawn = t.tick;
    }
    if (record_ticks) {
      cv::Mat small;
      cv::resize(image, small, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
      replay->ticks.emplace_back();
      cv::imencode(".jpg", small, replay->ticks.back());
    }
  }

  void WarnIfDifferent(const EpisodeResult& replayed) const {
    const auto recorded = replay_->RecordedOutcome(replayed.planner);
    if (recorded && *recorded != replayed.outcome) {
      std::fprintf(stderr,
                   "povbench: warning: %s:%d:%s replays as %s, the report "
                   "says %s (was it made by another version?)\n",
                   replayed.scenario.c_str(), replayed.pair,
                   replayed.planner.c_str(), OutcomeName(replayed.outcome),
                   OutcomeName(*recorded));
    }
  }

  std::string report_file_;
  PlannerRegistry registry_;
  EpisodeRef ref_;
  std::optional<ReportReplay> replay_;
};

void Write(const std::string& path, const cv::Mat& image) {
  const std::filesystem::path p(path);
  std::error_code error;
  if (p.has_parent_path()) {
    std::filesystem::create_directories(p.parent_path(), error);
  }
  bool written = false;
  try {
    written = cv::imwrite(path, image);
  } catch (const cv::Exception&) {  // OpenCV's internals are no one's news.
  }
  if (!written) {
    throw InputError(path, "", "cannot write image");
  }
}

// Refuses an --out that cannot be written before any episode is replayed:
// a directory, or an extension OpenCV cannot encode (for a video, one of
// the containers its FFmpeg backend writes mp4v into).
void CheckOut(const CliArgs& args, const std::string& out, bool video) {
  std::error_code error;
  if (std::filesystem::is_directory(out, error)) {
    args.Fail("--out", out + " is a directory; give a file name");
  }
  const std::string ext = std::filesystem::path(out).extension().string();
  const bool known =
      video ? (ext == ".mp4" || ext == ".avi" || ext == ".mkv" || ext == ".mov")
            : !ext.empty() && cv::haveImageWriter(out);
  if (!known) {
    args.Fail("--out",
              "cannot write \"" + ext + "\" files; use " +
                  (video ? ".mp4, .avi, .mkv or .mov" : ".png or .jpg"));
  }
}

int RenderScenario(const CliArgs& args, const std::string& out) {
  const Scenario scenario = LoadScenario(args.positional()[1]);
  Eigen::Vector3d start(0, 0, 0);
  Eigen::Vector2d goal(0, 0);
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
  MapStyle style;
  style.pixels_per_metre = args.Int("scale").value_or(kMapPixelsPerMetre);
  style.title =
      scenario.name +
      (args.Has("pair") ? ", pair " + *args.Value("pair") : std::string());
  Write(out, RenderMap(scenario, start, goal, {}, style));
  return 0;
}

// One frame of a video: the map at time t beside every planner's planning
// image of that tick, stacked.
cv::Mat VideoFrame(const Renderer& renderer, const std::vector<Replay>& replays,
                   size_t t, double dt, double scale) {
  cv::Mat map = renderer.Map(replays, t * dt, scale);
  std::vector<cv::Mat> panels;
  for (const Replay& r : replays) {
    panels.push_back(cv::imdecode(r.ticks[std::min(t, r.ticks.size() - 1)],
                                  cv::IMREAD_COLOR));
  }
  cv::Mat column;
  cv::vconcat(panels, column);
  // Both sides at the same height.
  const int height = std::max(map.rows, column.rows);
  cv::Mat frame(height, map.cols + column.cols, CV_8UC3,
                cv::Scalar(255, 255, 255));
  map.copyTo(frame(cv::Rect(0, 0, map.cols, map.rows)));
  column.copyTo(frame(cv::Rect(map.cols, 0, column.cols, column.rows)));
  return frame;
}

// Writes the episode video; returns the number of frames.
size_t WriteVideo(const Renderer& renderer, const std::vector<Replay>& replays,
                  double scale, double dt, int fps, const std::string& out) {
  size_t ticks = 0;
  for (const Replay& r : replays) {
    ticks = std::max(ticks, r.ticks.size());
  }
  cv::VideoWriter writer;
  cv::Size size;
  for (size_t t = 0; t < ticks; ++t) {
    cv::Mat frame = VideoFrame(renderer, replays, t, dt, scale);
    if (!writer.isOpened()) {
      // H.264 (libx264 through OpenCV's FFmpeg backend) plays in browsers
      // and on GitHub, and is several times smaller than MPEG-4 Part 2;
      // its 4:2:0 chroma needs even sides.
      size = cv::Size(frame.cols + frame.cols % 2, frame.rows + frame.rows % 2);
      writer.open(out, cv::CAP_FFMPEG,
                  cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
      if (!writer.isOpened()) {
        throw InputError(out, "",
                         "cannot open an H.264 video writer (OpenCV's FFmpeg "
                         "backend with libx264)");
      }
    }
    if (frame.size() != size) {
      // Every frame of the first one's size: pad, or (a frame that grew)
      // keep its top left.
      cv::Mat fitted(size, CV_8UC3, cv::Scalar(255, 255, 255));
      const cv::Rect common(0, 0, std::min(size.width, frame.cols),
                            std::min(size.height, frame.rows));
      frame(common).copyTo(fitted(common));
      frame = fitted;
    }
    writer.write(frame);
  }
  writer.release();
  return ticks;
}

}  // namespace

const CommandSpec& RenderCommandSpec() {
  static const CommandSpec spec{
      .name = "render",
      .usage =
          {"render map R.json --episode SCENARIO:PAIR [--planners A,B] --out "
           "FILE.png",
           "render tick R.json --episode SCENARIO:PAIR:PLANNER --tick T --out "
           "FILE.png",
           "render video R.json --episode SCENARIO:PAIR [--planners A,B] "
           "--out FILE.mp4",
           "render scenario SCENARIO.json [--pair K] --out FILE.png"},
      .summary =
          "top-down maps with trajectories, the planning image of a "
          "tick, episode videos (H.264), a scenario's map",
      .details =
          "Episodes are run again from the report's echo of its suite (runs "
          "are deterministic), so a failed episode renders straight from "
          "the report line that names it (SCENARIO:PAIR:PLANNER); a warning "
          "says when a replay ends otherwise than the report.",
      .options = {
          {.name = "episode",
           .value_name = "SCENARIO:PAIR[:PLANNER]",
           .help = "the episode (map, tick, video; the planner is required "
                   "for tick)"},
          {.name = "out",
           .value_name = "FILE",
           .help = "the image (.png, .jpg) or video (.mp4) to write "
                   "(required)"},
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
           .default_text = std::to_string(kMapPixelsPerMetre) + ", " +
                           std::to_string(kVideoPixelsPerMetre) + " for video",
           .help = "pixels per metre of the map"},
          {.name = "fps",
           .value_name = "N",
           .default_text = "the control rate, 10: real time",
           .help = "video frames per second (one frame per tick)"},
          {.name = "pair",
           .value_name = "K",
           .default_text = "none: no start or goal",
           .help = "the pair whose start and goal are drawn (scenario)"},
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
  CheckOut(args, out, what == "video");
  if (args.GetInt("tick") < 0) {
    args.Fail("--tick", "must be >= 0");
  }
  if (what == "scenario") {
    return RenderScenario(args, out);
  }
  if (what != "map" && what != "tick" && what != "video") {
    args.FailUsage("unknown render \"" + what +
                   "\" (known: map, tick, video, "
                   "scenario)");
  }
  Renderer renderer(args, args.positional()[1]);
  const EpisodeRef ref = ParseEpisode(args, what == "tick");
  renderer.Select(ref);
  const double scale = args.Int("scale").value_or(
      what == "video" ? kVideoPixelsPerMetre : kMapPixelsPerMetre);
  if (what == "map") {
    std::vector<Replay> replays;
    for (const PlannerVariant* v : renderer.Planners(args)) {
      replays.push_back(renderer.Run(*v, false, -1));
    }
    Write(out, renderer.Map(replays, 1e9, scale));
    std::cout << "wrote " << out << "\n";
    return 0;
  }
  if (what == "tick") {
    const int tick = args.GetInt("tick");
    const Replay replay =
        renderer.Run(*renderer.Planners(args).front(), false, tick);
    Write(out, replay.tick_image);
    if (replay.tick_drawn < tick) {
      std::cerr << "povbench render: --tick " << tick
                << " is past the episode's end; drew its last tick, "
                << replay.tick_drawn << "\n";
    }
    std::cout << "wrote " << out << " (tick " << replay.tick_drawn << ")\n";
    return 0;
  }
  // Video: every planner's planning images stacked beside the map.
  std::vector<Replay> replays;
  for (const PlannerVariant* v : renderer.Planners(args)) {
    replays.push_back(renderer.Run(*v, true, -1));
  }
  const double dt = 1.0 / renderer.prepared().scenario.robot.control_rate;
  const int fps =
      args.Int("fps").value_or(static_cast<int>(std::lround(1.0 / dt)));
  const size_t frames = WriteVideo(renderer, replays, scale, dt, fps, out);
  std::cout << "wrote " << out << " (" << frames << " frames)\n";
  return 0;
}

}  // namespace povbench
