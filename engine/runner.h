#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "engine/episode_worker.h"
#include "engine/suite.h"
#include "report/report.h"

namespace povbench {

// Where a run stands, after each finished episode and once at the end.
struct RunProgress {
  int planned = 0;    // Episodes of this shard.
  int done = 0;       // Finished: resumed and run now.
  int resumed = 0;    // Found finished before the run.
  int successes = 0;  // Among the finished.
  bool finished = false;
  bool interrupted = false;
};
using ProgressCallback = std::function<void(const RunProgress&)>;

struct RunOptions {
  std::string out = "reports/latest.json";
  int jobs = 0;   // 0: the number of cores.
  int shard = 0;  // 0-based.
  int shards = 1;
  bool resume = false;  // Skip the episodes `out` and its journal hold.
  // Which planners' episodes run in worker processes: by default those
  // not built in (plugins), whose crashes must not take the run down.
  Isolation isolate = Isolation::kPlugins;
  std::string command;           // The command line, for provenance.
  ProgressCallback on_progress;  // Called under the run's lock; optional.
};

struct RunResult {
  Report report;    // Every finished episode, resumed ones included.
  int ran = 0;      // Episodes run now.
  int skipped = 0;  // Episodes found done (resume).
  int planned = 0;  // Episodes of this shard.
  bool interrupted = false;
  // Asked for but not in the report (0 unless interrupted): a run with
  // missing episodes must never look like a finished one.
  int missing = 0;
  double wall_s = 0.0;
  double simulated_s = 0.0;  // Sum of the episodes' simulated time.
};

// Runs every episode of the suite (of this shard; skipping those already
// in the report when resuming) on `jobs` threads. Each episode gets a fresh
// world and planner and a random stream from (suite seed, scenario, pair),
// so results do not depend on threads, order or shards. The report at
// `out` is rewritten atomically as episodes finish (after the first, then
// at most once a second and a fiftieth of the time) and at the end, and every
// finished episode is also appended to its journal at once (engine/journal.h),
// so a kill loses nothing that finished. `cancel` stops the run early (Ctrl-C).
// The run holds a lock on `out` (common/output_lock.h) throughout; a report
// that cannot be written stops the run with an InputError once the episodes
// under way have reached the journal.
RunResult RunSuite(const Suite& suite, const RunOptions& options,
                   const std::atomic<bool>& cancel);

}  // namespace povbench
