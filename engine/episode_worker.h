#pragma once

#include <atomic>
#include <functional>

#include "engine/episode.h"
#include "report/episode_result.h"

namespace povbench {

// Which planners run their episodes in a worker process (`--isolate`).
enum class Isolation {
  kNone,     // Every episode in povbench's own process.
  kPlugins,  // Planners from plugins (code povbench does not know).
  kAll,      // Every planner.
};

// One episode, run from start to end in a worker process forked for it
// (world, camera and planner: frames never cross a process boundary), so
// that whatever the planner does ends only this episode:
//  - a crash (segfault, abort), exit() or a worker killed for memory is
//    planner_error, naming the signal or the exit status;
//  - a planner call that does not return within `limits.call_s` (the
//    worker sends a heartbeat after every call), or an episode beyond
//    `limits.episode_s`, is planner_timeout: the worker is killed one
//    second after the limit;
//  - `cancel` kills the worker (the result is then the unstarted episode).
// The worker runs `episode(heartbeat)` on the memory it shares with the
// parent at the fork (the prepared scenario, the planner's spec and seed)
// and returns its result serialised as the report's episode JSON, so the
// result equals the in-process one. Anything that can run an episode in
// this process (a plugin, a Python planner) can be isolated this way.
using WorkerEpisode =
    std::function<EpisodeResult(const std::function<void()>& heartbeat)>;
EpisodeResult RunEpisodeInWorker(const EpisodeResult& unstarted,
                                 const WallLimits& limits,
                                 const WorkerEpisode& episode,
                                 const std::atomic<bool>& cancel);

}  // namespace povbench
