#include "engine/runner.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "common/input_error.h"
#include "common/output_lock.h"
#include "engine/episode.h"
#include "engine/journal.h"
#include "engine/machine_speed.h"
#include "engine/prepared_scenario.h"
#include "engine/provenance.h"
#include "engine/scenario_geometry.h"

namespace povbench {

namespace {

using Clock = std::chrono::steady_clock;

struct Task {
  size_t scenario;
  size_t pair;
  int repeat;
  size_t variant;
};

int JobCount(int requested) {
  return std::max(
      1, requested > 0 ? requested
                       : static_cast<int>(std::thread::hardware_concurrency()));
}

// Runs `work(i)` for i in [0, n) on up to `jobs` threads, each taking the
// next index until none is left or `stop` says so.
void ParallelFor(size_t n, int jobs, const std::function<void(size_t)>& work,
                 const std::function<bool()>& stop = nullptr) {
  std::atomic<size_t> next{0};
  auto loop = [&] {
    for (size_t i; !(stop && stop()) && (i = next++) < n;) {
      work(i);
    }
  };
  std::vector<std::jthread> pool;
  for (int t = 0; t < std::min<int>(jobs, std::max<size_t>(n, 1)); ++t) {
    pool.emplace_back(loop);
  }
}

// Parses the scenarios and draws their pairs, in parallel (pairs need
// shortest paths); the first scenario's error is thrown.
std::vector<PreparedScenario> PrepareAll(const Suite& suite, int jobs) {
  std::vector<PreparedScenario> scenarios(suite.scenarios.size());
  std::vector<std::unique_ptr<InputError>> errors(suite.scenarios.size());
  ParallelFor(suite.scenarios.size(), jobs, [&](size_t i) {
    try {
      scenarios[i] = PrepareScenario(suite.scenarios[i], suite.seed);
    } catch (const InputError& e) {
      errors[i] = std::make_unique<InputError>(e);
    }
  });
  for (auto& e : errors) {
    if (e) {
      throw *e;
    }
  }
  return scenarios;
}

// The episodes of this shard in a fixed order (scenario, pair, repeat,
// variant), less those found finished.
std::vector<Task> PlanTasks(const Suite& suite,
                            const std::vector<PreparedScenario>& scenarios,
                            const RunOptions& options,
                            const std::set<std::string>& done,
                            RunResult* result) {
  std::vector<Task> tasks;
  size_t index = 0;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    const int repeats = scenarios[s].scenario.episodes.repeats;
    for (size_t p = 0; p < scenarios[s].pairs.size(); ++p) {
      for (int r = 0; r < repeats; ++r) {
        for (size_t v = 0; v < suite.planners.size(); ++v, ++index) {
          if (static_cast<int>(index % options.shards) != options.shard) {
            continue;
          }
          ++result->planned;
          if (done.count(EpisodeKey(scenarios[s].scenario.name,
                                    scenarios[s].pairs[p].index,
                                    suite.planners[v].name, r))) {
            ++result->skipped;
          } else {
            tasks.push_back({s, p, r, v});
          }
        }
      }
    }
  }
  return tasks;
}

// One episode with a fresh planner; a planner that cannot even be made
// fails its own episode.
EpisodeResult RunInProcess(const EpisodeSetup& setup,
                           const PlannerVariant& variant,
                           const PreparedScenario& ps) {
  try {
    std::unique_ptr<Planner> planner =
        variant.info->create(variant.values, MakePlannerContext(ps.scenario));
    return RunEpisode(setup, *planner);
  } catch (const std::exception& e) {
    EpisodeResult episode = UnstartedEpisode(setup);
    episode.outcome = Outcome::kPlannerError;
    episode.reason = std::string("the planner could not be made: ") + e.what();
    return episode;
  }
}

// Every built-in planner is made once on every scenario's camera and robot
// before any episode runs, so that parameters a scenario cannot honour (a
// threshold in metres its camera does not see) refuse the run with one line
// naming the variant and the parameter, instead of failing each episode.
// Plugins and Python planners are left to their episodes: making one runs
// code that isolation keeps out of this process.
void CheckBuiltinsFitScenarios(const Suite& suite,
                               const std::vector<PreparedScenario>& scenarios) {
  for (const PlannerVariant& variant : suite.planners) {
    if (variant.info->origin != "built-in") {
      continue;
    }
    for (const PreparedScenario& ps : scenarios) {
      try {
        variant.info->create(variant.values, MakePlannerContext(ps.scenario));
      } catch (const ParamError& e) {
        throw InputError(
            suite.file, variant.name + "." + e.name(),
            "on scenario " + ps.scenario.name + ": " + e.problem());
      }
    }
  }
}

// Python planners always run in process: forking a process whose embedded
// interpreter other threads may hold would deadlock the worker. Their
// exceptions are caught as any planner's.
bool Isolated(const PlannerVariant& variant, Isolation isolate) {
  const std::string& origin = variant.info->origin;
  if (origin.rfind("python:", 0) == 0) {
    return false;
  }
  return isolate == Isolation::kAll ||
         (isolate == Isolation::kPlugins && origin != "built-in");
}

EpisodeResult RunTask(const Suite& suite, const PreparedScenario& ps,
                      const Task& t, Isolation isolate,
                      const std::atomic<bool>& cancel) {
  const PlannerVariant& variant = suite.planners[t.variant];
  EpisodeSetup setup = MakeEpisodeSetup(suite, ps, t.pair, t.repeat, variant);
  setup.cancel = &cancel;
  if (!Isolated(variant, isolate)) {
    return RunInProcess(setup, variant, ps);
  }
  return RunEpisodeInWorker(
      UnstartedEpisode(setup), setup.limits,
      [&](const std::function<void()>& heartbeat) {
        EpisodeSetup in_worker = setup;
        in_worker.cancel = nullptr;  // The parent kills the worker instead.
        in_worker.on_act = heartbeat;
        return RunInProcess(in_worker, variant, ps);
      },
      cancel);
}

// The finished episodes, the report on disk and the journal, shared by the
// worker threads under one lock.
class Collector {
 public:
  Collector(const RunOptions& options, nlohmann::json context,
            std::vector<EpisodeResult> previous, RunResult* result)
      : options_(options),
        context_(std::move(context)),
        finished_(std::move(previous)),
        result_(result) {
    for (const EpisodeResult& e : finished_) {
      successes_ += e.success();
    }
  }

  void OpenJournal() {
    journal_ = std::make_unique<Journal>(options_.out,
                                         context_.value("run_fingerprint", ""));
  }

  void Add(EpisodeResult episode, double workload_ms) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      AddLocked(std::move(episode), workload_ms);
    } catch (const InputError& e) {  // A full disk, say: stop the run.
      if (!write_error_) {
        write_error_ = std::make_unique<InputError>(e);
      }
    }
  }

  // The first report or journal write that failed; the run then stops.
  const InputError* write_error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return write_error_.get();
  }

  // The last report, summarised once: written, then the run's result.
  void Finish() {
    Notify(true);
    Report report = Snapshot(std::move(finished_));
    if (!write_error_) {
      WriteReport(options_.out, report);
    }
    if (write_error_) {
      throw *write_error_;
    }
    if (journal_ && !result_->interrupted) {
      journal_->Remove();
    }
    result_->report = std::move(report);
  }

 private:
  void AddLocked(EpisodeResult episode, double workload_ms) {
    workload_ms_.push_back(workload_ms);
    journal_->Append(episode);
    successes_ += episode.success();
    result_->simulated_s += episode.time_s;
    finished_.push_back(std::move(episode));
    ++result_->ran;
    Notify(false);
    // The report on disk follows the run (the journal holds the rest
    // between writes): the first episode at once, then at most once a
    // second and at most a fiftieth of the time, since a write grows with
    // the episodes done (and holds the lock every worker adds through), so
    // large sweeps do not spend their time rewriting it.
    const auto wait = std::max<Clock::duration>(std::chrono::seconds(1),
                                                50 * last_write_cost_);
    if (result_->ran == 1 || Clock::now() - last_write_ > wait) {
      Write();
    }
  }

  void Notify(bool finished) const {
    if (options_.on_progress) {
      options_.on_progress({result_->planned, result_->skipped + result_->ran,
                            result_->skipped, successes_, finished,
                            result_->interrupted});
    }
  }

  void Write() {
    const auto start = Clock::now();
    WriteReport(options_.out, Snapshot(finished_));
    last_write_ = Clock::now();
    last_write_cost_ = last_write_ - start;
  }

  Report Snapshot(std::vector<EpisodeResult> episodes) {
    Report r;
    context_["machine_speed_ms"] = MachineSpeedMs();
    r.context = context_;
    r.episodes = std::move(episodes);
    Summarize(&r);
    return r;
  }

  // The median of the fixed workload's times before each episode run now
  // (engine/machine_speed.h); a run that resumed everything times it once.
  double MachineSpeedMs() {
    if (workload_ms_.empty()) {
      workload_ms_.push_back(TimeFixedWorkloadMs(12));
    }
    std::vector<double> sorted = workload_ms_;
    const auto mid = sorted.begin() + sorted.size() / 2;
    std::nth_element(sorted.begin(), mid, sorted.end());
    return *mid;
  }

  const RunOptions& options_;
  nlohmann::json context_;
  std::vector<double> workload_ms_;
  std::vector<EpisodeResult> finished_;
  RunResult* result_;
  std::unique_ptr<Journal> journal_;
  std::unique_ptr<InputError> write_error_;
  std::mutex mutex_;
  int successes_ = 0;
  Clock::time_point last_write_ = Clock::now();
  Clock::duration last_write_cost_{};
};

}  // namespace

RunResult RunSuite(const Suite& suite, const RunOptions& options,
                   const std::atomic<bool>& cancel) {
  const auto start = Clock::now();
  RunResult result;
  nlohmann::json context = BuildContext(suite, options.command);
  context["shard"] =
      std::to_string(options.shard + 1) + "/" + std::to_string(options.shards);
  const OutputLock lock(options.out, options.command);
  std::vector<EpisodeResult> previous;
  if (options.resume) {
    previous = FinishedEpisodes(options.out, context["run_fingerprint"],
                                context["shard"]);
  }
  std::set<std::string> done;
  for (const EpisodeResult& e : previous) {
    done.insert(EpisodeKey(e));
  }
  const int jobs = JobCount(options.jobs);
  const std::vector<PreparedScenario> scenarios = PrepareAll(suite, jobs);
  CheckBuiltinsFitScenarios(suite, scenarios);
  context["scenarios"] = nlohmann::json::object();
  for (const PreparedScenario& ps : scenarios) {
    context["scenarios"][ps.scenario.name] =
        ScenarioGeometryJsonOf(ps.scenario, ps.pairs);
  }
  const std::vector<Task> tasks =
      PlanTasks(suite, scenarios, options, done, &result);

  Collector collector(options, std::move(context), std::move(previous),
                      &result);
  if (!tasks.empty()) {
    collector.OpenJournal();
  }
  ParallelFor(
      tasks.size(), jobs,
      [&](size_t i) {
        const double workload_ms = TimeFixedWorkloadMs(1);
        EpisodeResult episode = RunTask(suite, scenarios[tasks[i].scenario],
                                        tasks[i], options.isolate, cancel);
        if (!cancel.load()) {  // Cut short: not a result.
          collector.Add(std::move(episode), workload_ms);
        }
      },
      [&] { return cancel.load() || collector.write_error() != nullptr; });
  result.interrupted =
      cancel.load() && result.ran + result.skipped < result.planned;
  collector.Finish();
  result.missing = result.planned - result.ran - result.skipped;
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace povbench
