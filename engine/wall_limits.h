#pragma once

namespace povbench {

// The watchdogs of an episode, in wall-clock seconds (docs/formats.md,
// suites, `limits`). The defaults are over 100 times the slowest built-in
// planner's worst call and episode, so that a well-behaved planner's
// results never depend on the machine.
struct WallLimits {
  double call_s = 30.0;           // One planner call (Act, or making it).
  double episode_s = 3600.0;      // The whole episode.
  double worker_memory_mb = 0.0;  // Isolated worker's address space; 0: none.
};

}  // namespace povbench
