#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/data_paths.h"
#include "app/interrupt.h"
#include "app/output_path.h"
#include "app/plugins.h"
#include "app/progress.h"
#include "engine/runner.h"
#include "engine/suite.h"
#include "engine/suite_changes.h"
#include "report/table.h"
#include "world/sensors/sensor_specs.h"
#include <pthread.h>

namespace povbench {

namespace {

// Where a run writes its report unless --out says otherwise.
constexpr const char* kDefaultOut = "reports/latest.json";

// Exit status of a run cut short by Ctrl-C or a kill signal (128 + SIGINT).
constexpr int kInterrupted = 130;

std::string JoinArgs(const std::string& command,
                     const std::vector<std::string>& argv) {
  std::string line = "povbench " + command;
  for (const std::string& a : argv) {
    line += " " + a;
  }
  return line;
}

// Parses --shard i/N (1 <= i <= N) into a 0-based index.
void ParseShard(const CliArgs& args, int* shard, int* shards) {
  const auto value = args.Value("shard");
  if (!value) {
    return;
  }
  int i = 0, n = 0;
  char extra = 0;
  if (std::sscanf(value->c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 ||
      i < 1 || i > n) {
    args.Fail("--shard",
              "expected i/N with 1 <= i <= N, got \"" + *value + "\"");
  }
  *shard = i - 1;
  *shards = n;
}

// A seed option (`--seed`, `--perturbation-seed`): a number >= 0, or
// nullopt when absent.
std::optional<uint64_t> ReadSeed(const CliArgs& args, const std::string& name) {
  const std::optional<int> given = args.Int(name);
  if (!given) {
    return std::nullopt;
  }
  const int seed = *given;
  if (seed < 0) {
    args.Fail("--" + name, "must be >= 0");
  }
  return static_cast<uint64_t>(seed);
}

// --planners a,b: at least one name, each once (a name given twice would
// run and store its episodes twice).
std::vector<std::string> ReadPlannerNames(const CliArgs& args) {
  std::vector<std::string> names = args.List("planners");
  if (names.empty()) {
    args.Fail("--planners", "expected a comma-separated list of planners");
  }
  for (size_t i = 0; i < names.size(); ++i) {
    if (std::find(names.begin(), names.begin() + i, names[i]) !=
        names.begin() + i) {
      args.Fail("--planners", "\"" + names[i] + "\" is named twice");
    }
  }
  return names;
}

// More pairs than a scenario may ask for (world/scenario/) is refused
// before any pair is drawn.
constexpr int kMaxPairs = 100000;

SuiteChanges ReadChanges(const CliArgs& args) {
  SuiteChanges changes;
  if (args.Has("planners")) {
    changes.planners = ReadPlannerNames(args);
  }
  changes.params = args.Values("param");
  if (const std::optional<int> pairs = args.Int("pairs")) {
    if (*pairs < 1 || *pairs > kMaxPairs) {
      args.Fail("--pairs",
                "must be within [1, " + std::to_string(kMaxPairs) + "]");
    }
    changes.pairs = *pairs;
  }
  changes.seed = ReadSeed(args, "seed");
  if (const std::optional<int> repeats = args.Int("repeats")) {
    if (*repeats < 1 || *repeats > 1000) {
      args.Fail("--repeats", "must be within [1, 1000]");
    }
    changes.repeats = *repeats;
  }
  changes.perturbation_seed = ReadSeed(args, "perturbation-seed");
  if (args.Has("segmentation")) {
    changes.segmentation =
        ParseSegmentationSpec(*args.Value("segmentation"), "--segmentation");
  }
  changes.record_trajectories = args.Has("trajectories");
  return changes;
}

// --isolate none|plugins|all (engine/episode_worker.h).
Isolation ReadIsolation(const CliArgs& args) {
  const std::string value = args.Get("isolate");
  if (value == "none") {
    return Isolation::kNone;
  }
  if (value == "plugins") {
    return Isolation::kPlugins;
  }
  if (value != "all") {
    args.Fail("--isolate",
              "expected none, plugins or all, got \"" + value + "\"");
  }
  return Isolation::kAll;
}

// While a run is in progress, a planner in povbench's own process (--isolate
// none) that calls exit() would end povbench with the planner's status
// (0: a green CI) and a report lacking episodes. The exit handler turns that
// into status 3. Process-wide by nature (exit() is), hence static; a forked
// worker clears it, since its exit is its parent's to judge.
std::atomic<bool>& RunInProgress() {
  static std::atomic<bool> in_progress{false};
  return in_progress;
}

// Arms the exit handler for its lifetime (a run that throws disarms it).
class ExitGuard {
 public:
  ExitGuard() {
    Install();
    RunInProgress().store(true);
  }
  ~ExitGuard() { RunInProgress().store(false); }

 private:
  static void Install();
};

void ExitGuard::Install() {
  static const bool installed = [] {
    std::atexit([] {
      if (RunInProgress().load()) {
        std::fputs(
            "povbench: internal error: a planner ended the process (exit()) "
            "during the run; the report lacks episodes: `--resume` runs them, "
            "`--isolate plugins` keeps such a planner in a worker\n",
            stderr);
        std::_Exit(3);
      }
    });
    ::pthread_atfork(nullptr, nullptr, [] { RunInProgress().store(false); });
    return true;
  }();
  (void)installed;
}

RunOptions ReadOptions(const CliArgs& args, const std::string& command,
                       const std::vector<std::string>& argv,
                       const std::string& default_out) {
  RunOptions options;
  options.out = args.Value("out").value_or(default_out);
  if (const std::optional<int> jobs = args.Int("jobs")) {
    if (*jobs < 1) {
      args.Fail("--jobs", "must be >= 1");
    }
    options.jobs = *jobs;
  }
  ParseShard(args, &options.shard, &options.shards);
  options.isolate = ReadIsolation(args);
  options.resume = args.Has("resume");
  options.command = JoinArgs(command, argv);
  return options;
}

void PrintSummary(const RunResult& r, const Suite& suite) {
  const double rate = r.wall_s > 0.0 ? r.ran / r.wall_s : 0.0;
  const double factor = r.wall_s > 0.0 ? r.simulated_s / r.wall_s : 0.0;
  std::fprintf(stderr,
               "povbench: suite %s: %d episodes run, %d resumed, %.1f s wall, "
               "%.2f episodes/s, real-time factor %.1f\n",
               suite.name.c_str(), r.ran, r.skipped, r.wall_s, rate, factor);
}

int Run(const std::vector<std::string>& argv, std::vector<std::string> files,
        const std::string& default_out) {
  const CliArgs args(RunCommandSpec(), argv);
  const std::string command = "run";
  for (const std::string& f : args.positional()) {
    files.push_back(InputPath(f));
  }
  if (files.empty()) {
    args.FailUsage();
  }
  const PlannerRegistry registry = RegistryWithPlugins(args, files);
  std::vector<Suite> suites;
  for (const std::string& f : files) {
    suites.push_back(LoadSuiteOrScenario(f, registry));
  }
  Suite suite = CombineSuites(std::move(suites));
  ApplyChanges(ReadChanges(args), &suite);
  RunOptions options = ReadOptions(args, command, argv, default_out);
  std::vector<std::string> inputs = files;
  for (const SuiteScenario& s : suite.scenarios) {
    inputs.push_back(s.path);
  }
  for (const std::string& p : args.Values("plugin")) {
    inputs.push_back(p);
  }
  CheckOutputPath(options.out, inputs);
  const bool quiet = args.Has("quiet");
  ProgressBar bar(quiet ? ProgressBar::Mode::kQuiet : ProgressBar::ForStderr());
  options.on_progress = [&bar](const RunProgress& p) { bar.Show(p); };

  const InterruptWatch interrupt;
  const RunResult result = [&] {
    const ExitGuard guard;
    return RunSuite(suite, options, interrupt.cancelled());
  }();
  if (!quiet) {
    PrintSummary(result, suite);
  }
  std::cout << FormatTables(result.report, TableFormat::kMarkdown);
  if (!quiet) {
    std::fprintf(stderr, "povbench: report written to %s\n",
                 options.out.c_str());
  }
  if (result.interrupted) {
    std::fprintf(stderr,
                 "povbench: interrupted; `--resume` with the same --out "
                 "runs what is left\n");
    return kInterrupted;
  }
  if (result.missing > 0) {
    std::fprintf(stderr,
                 "povbench: internal error: the report lacks %d of the %d "
                 "episodes asked for\n",
                 result.missing, result.planned);
    return 3;
  }
  return 0;
}

}  // namespace

const CommandSpec& RunCommandSpec() {
  static const CommandSpec spec{
      .name = "run",
      .usage = {"run SUITE_OR_SCENARIO.json... [OPTIONS]"},
      .summary =
          "run suites or scenarios (a scenario alone runs every "
          "built-in planner) into a report; the table on stdout",
      .details =
          "Progress goes to stderr, the Markdown table to stdout. Every "
          "finished episode is journaled at once (R.json.partial.jsonl), so "
          "an interrupted run (exit 130) resumes with --resume and the same "
          "--out.\n\n"
          "Planner names: --planners takes the suite's variant names "
          "(povnav, povnav+, i-dwa, i-dwa+, dwa-full in the shipped suites), "
          "each a planner type (povnav, idwa, dwa) with parameters; "
          "`povbench planners` lists both.\n\n"
          "Examples:\n\n"
          "  povbench run scenarios/suites/smoke.json --out /tmp/smoke.json\n"
          "  povbench run scenarios/env3.json --planners povnav,i-dwa --pairs "
          "5\n"
          "  povbench run scenarios/env1.json --param povnav.max_speed=0.8",
      .options = {
          {.name = "out",
           .value_name = "R.json",
           .default_value = kDefaultOut,
           .help = "the report to write"},
          {.name = "jobs",
           .value_name = "N",
           .default_text = "every core",
           .help = "episodes run at once"},
          {.name = "planners",
           .value_name = "A,B",
           .default_text = "every variant of the suite",
           .help = "the planner variants to run, by suite name"},
          {.name = "param",
           .repeatable = true,
           .value_name = "PLANNER.KEY=VALUE",
           .help = "set a parameter of the variants named PLANNER, or of "
                   "every variant of planner type PLANNER "
                   "(`povbench planners` lists the keys)"},
          {.name = "pairs",
           .value_name = "N",
           .default_text = "as the scenarios say",
           .help = "start/goal pairs per scenario"},
          {.name = "repeats",
           .value_name = "K",
           .default_text = "as the scenarios say, usually 1",
           .help = "perturbed trials of every pair, within [1, 1000]"},
          {.name = "seed",
           .value_name = "S",
           .default_text = "0: the scenarios' own",
           .help = "a run seed: other pairs and other random streams"},
          {.name = "perturbation-seed",
           .value_name = "P",
           .default_text = "the suite's, 0",
           .help = "other perturbed trials of the same pairs"},
          {.name = "segmentation",
           .value_name = "SPEC",
           .default_text = "the suite's, perfect",
           .help = "the segmentation model: perfect, "
                   "noisy:flip=0.05,jitter=2,... or a JSON object"},
          {.name = "shard",
           .value_name = "i/N",
           .default_text = "1/1",
           .help = "run the i-th of N shards (join them with merge)"},
          {.name = "resume",
           .takes_value = false,
           .help = "keep the episodes --out and its journal already hold"},
          PluginOption(),
          PythonOption(),
          {.name = "isolate",
           .value_name = "none|plugins|all",
           .default_value = "plugins",
           .help = "which planners' episodes run in a forked worker process, "
                   "so that a crash, exit() or hang ends only that episode "
                   "(docs/reliability.md); Python planners always run in "
                   "process"},
          {.name = "trajectories",
           .takes_value = false,
           .help = "record every episode's trajectory in the report"},
          {.name = "quiet",
           .takes_value = false,
           .help = "no progress and no summary on stderr"},
      }};
  return spec;
}

int RunRunCommand(const std::vector<std::string>& argv) {
  return Run(argv, {}, kDefaultOut);
}

int RunMainJob(const std::vector<std::string>& argv) {
  return Run(argv, {DefaultDataPath("scenarios/suites/paper.json")},
             kDefaultOut);
}

}  // namespace povbench
