#include "app/render_replay.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "app/plugins.h"
#include "app/python_planners.h"
#include "render/map_render.h"
#include "report/report.h"

namespace povbench {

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

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f s", t);
  return text;
}

EpisodeReplays::EpisodeReplays(const CliArgs& args,
                               const std::string& report_file)
    : report_file_(report_file),
      registry_(
          RegistryWithPlugins(args, {}, PythonSpecsOfReport(report_file))) {}

void EpisodeReplays::Select(const EpisodeRef& ref) {
  ref_ = ref;
  replay_.emplace(ReadReport(report_file_), report_file_, registry_,
                  ref.scenario, ref.pair, ref.repeat);
}

std::vector<const PlannerVariant*> EpisodeReplays::Planners(
    const CliArgs& args) const {
  return replay_->Variants(ref_.planner.empty()
                               ? args.List("planners")
                               : std::vector<std::string>{ref_.planner},
                           "--planners");
}

Replay EpisodeReplays::Run(const PlannerVariant& variant, bool record_ticks,
                           int wanted) const {
  Replay replay;
  replay.planner = variant.name;
  TickCallback on_tick;
  if (record_ticks || wanted >= 0) {
    on_tick = [&](const TickView& t) {
      const cv::Mat labels = t.frame ? t.frame->labels : cv::Mat();
      if (record_ticks) {
        replay.ticks.emplace_back(labels, *t.observation, *t.trace);
      }
      // Every tick up to the wanted one is kept, so that an episode that
      // ends before it leaves its last tick (not its first).
      if (wanted >= 0 && t.tick <= wanted) {
        replay.tick.emplace(labels, *t.observation, *t.trace);
        replay.tick_drawn = t.tick;
        replay.tick_time = t.time;
      }
    };
  }
  replay.result = replay_->Run(variant, on_tick);
  WarnIfDifferent(replay.result);
  return replay;
}

std::vector<MapTrack> EpisodeReplays::Tracks(const std::vector<Replay>& replays,
                                             double until_s) const {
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
  return tracks;
}

std::string EpisodeReplays::Title(double until_s) const {
  return ref_.scenario + ", pair " + std::to_string(ref_.pair) +
         (ref_.repeat > 0 ? ", trial " + std::to_string(ref_.repeat)
                          : std::string()) +
         "  (t <= " + Seconds(until_s) + ")";
}

void EpisodeReplays::WarnIfDifferent(const EpisodeResult& replayed) const {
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

}  // namespace povbench
