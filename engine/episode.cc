#include "engine/episode.h"

#include <cstdio>
#include <exception>
#include <string>

#include "common/fixed_text.h"
#include "engine/compute_timer.h"
#include "engine/episode_stepper.h"

namespace povbench {

namespace {

std::string FormatSeconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g s", s);
  return text;
}

}  // namespace

std::string CallLimitReason(const WallLimits& limits, double took_s) {
  std::string took = took_s > 0.0 ? Rounded(took_s) + " s" : "longer";
  return "a planner call took " + took +
         ", beyond limits.call_s = " + FormatSeconds(limits.call_s);
}

std::string EpisodeLimitReason(const WallLimits& limits) {
  return "the episode ran beyond limits.episode_s = " +
         FormatSeconds(limits.episode_s) + " of wall-clock time";
}

EpisodeResult UnstartedEpisode(const EpisodeSetup& setup) {
  EpisodeResult result;
  result.scenario = setup.scenario->name;
  result.pair = setup.pair.index;
  result.repeat = setup.repeat;
  result.planner = setup.planner_name;
  result.optimal_length_m = setup.pair.optimal_length;
  return result;
}

EpisodeResult RunEpisode(const EpisodeSetup& setup, Planner& planner,
                         const TickCallback& on_tick) {
  EpisodeStepper episode(setup, planner.needs());
  PlannerTrace trace;
  while (!episode.done()) {
    if (on_tick) {
      trace.Clear();
    }
    Action action;
    ComputeTimer timer;
    try {
      timer.Start();
      action = planner.Act(episode.observation(), on_tick ? &trace : nullptr);
      episode.RecordCompute(timer.WallMs(), timer.CpuMs());
    } catch (const std::exception& e) {
      episode.EndWithPlannerError(std::string("the planner threw: ") +
                                  e.what());
      break;
    } catch (...) {
      episode.EndWithPlannerError("the planner threw a non-standard exception");
      break;
    }
    if (setup.on_act) {
      setup.on_act();  // The isolating worker's heartbeat.
    }
    const double call_s = timer.WallMs() / 1e3;
    if (call_s > setup.limits.call_s) {
      episode.EndWithPlannerTimeout(CallLimitReason(setup.limits, call_s));
      break;
    }
    if (!episode.Command(action)) {
      break;
    }
    if (on_tick) {
      const Observation& obs = episode.observation();
      on_tick({episode.tick(), obs.time, episode.tick_pose(), &obs,
               episode.frame(), &trace, action, episode.tick_clearance()});
    }
    episode.RunToNextTick();
  }
  return episode.Result();
}

}  // namespace povbench
