#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "engine/report_replay.h"
#include "planners/registry/registry.h"
#include "render/map_style.h"
#include "render/planning_snapshot.h"
#include "report/episode_result.h"

namespace povbench {

// `--episode SCENARIO:PAIR[:PLANNER]` and `--repeat R`.
struct EpisodeRef {
  std::string scenario;
  int pair = 0;
  std::string planner;  // Empty: every planner.
  int repeat = 0;       // The trial of the pair (--repeat).
};

EpisodeRef ParseEpisode(const CliArgs& args, bool need_planner);

// One planner's episode, run again, with what a render needs of it.
struct Replay {
  std::string planner;
  EpisodeResult result;
  std::vector<PlanningSnapshot> ticks;  // Every tick, when recorded.
  // The asked-for tick, or the episode's last when it ended before.
  std::optional<PlanningSnapshot> tick;
  int tick_drawn = -1;
  double tick_time = 0.0;  // s
};

// The episodes of one pair of a report, run again (ReportReplay), and the
// map of them.
class EpisodeReplays {
 public:
  EpisodeReplays(const CliArgs& args, const std::string& report_file);

  // Prepares the scenario of `ref` and checks the pair exists.
  void Select(const EpisodeRef& ref);
  std::vector<const PlannerVariant*> Planners(const CliArgs& args) const;

  // Runs the episode of `variant` again; keeps every tick's planning
  // snapshot when `record_ticks`, and tick `wanted` (>= 0).
  Replay Run(const PlannerVariant& variant, bool record_ticks,
             int wanted) const;

  // The replays' trajectories up to `until_s`, in the planners' colours,
  // labelled with their outcomes.
  std::vector<MapTrack> Tracks(const std::vector<Replay>& replays,
                               double until_s) const;
  // "env3, pair 7  (t <= 12.3 s)".
  std::string Title(double until_s) const;

  const PreparedScenario& prepared() const { return replay_->prepared(); }
  const EpisodePair& pair() const { return replay_->pair(); }

 private:
  void WarnIfDifferent(const EpisodeResult& replayed) const;

  std::string report_file_;
  PlannerRegistry registry_;
  EpisodeRef ref_;
  std::optional<ReportReplay> replay_;
};

// "12.3 s".
std::string Seconds(double t);

}  // namespace povbench
