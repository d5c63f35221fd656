#include <cstdio>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/interrupt.h"
#include "app/plugins.h"
#include "app/progress.h"
#include "app/suite_changes.h"
#include "engine/runner.h"
#include "engine/suite.h"
#include "report/table.h"
#include "world/sensors/sensor_specs.h"

namespace povbench {

namespace {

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

SuiteChanges ReadChanges(const CliArgs& args) {
  SuiteChanges changes;
  if (args.Has("planners")) {
    changes.planners = args.List("planners");
  }
  changes.pairs = args.IntOr("pairs", 0);
  if (args.Has("pairs") && changes.pairs < 1) {
    args.Fail("--pairs", "must be >= 1");
  }
  if (args.Has("seed")) {
    const int seed = args.IntOr("seed", 0);
    if (seed < 0) {
      args.Fail("--seed", "must be >= 0");
    }
    changes.seed = static_cast<uint64_t>(seed);
  }
  changes.repeats = args.IntOr("repeats", 0);
  if (args.Has("repeats") && (changes.repeats < 1 || changes.repeats > 1000)) {
    args.Fail("--repeats", "must be within [1, 1000]");
  }
  if (args.Has("perturbation-seed")) {
    const int seed = args.IntOr("perturbation-seed", 0);
    if (seed < 0) {
      args.Fail("--perturbation-seed", "must be >= 0");
    }
    changes.perturbation_seed = static_cast<uint64_t>(seed);
  }
  if (args.Has("segmentation")) {
    changes.segmentation =
        ParseSegmentationSpec(*args.Value("segmentation"), "--segmentation");
  }
  changes.record_trajectories = args.Has("trajectories");
  return changes;
}

RunOptions ReadOptions(const CliArgs& args, const std::string& command,
                       const std::vector<std::string>& argv,
                       const std::string& default_out) {
  RunOptions options;
  options.out = args.ValueOr("out", default_out);
  options.jobs = args.IntOr("jobs", 0);
  if (args.Has("jobs") && options.jobs < 1) {
    args.Fail("--jobs", "must be >= 1");
  }
  ParseShard(args, &options.shard, &options.shards);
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

int Run(const std::string& command, const std::vector<std::string>& argv,
        std::vector<std::string> files, const std::string& default_out) {
  const CliArgs args(command, argv,
                     {{"out"},
                      {"jobs"},
                      {"planners"},
                      {"pairs"},
                      {"repeats"},
                      {"seed"},
                      {"perturbation-seed"},
                      {"segmentation"},
                      {"shard"},
                      {"resume", false},
                      {"plugin", true, true},
                      {"python", true, true},
                      {"trajectories", false},
                      {"quiet", false}});
  for (const std::string& f : args.positional()) {
    files.push_back(f);
  }
  if (files.empty()) {
    args.Fail("arguments",
              "usage: povbench run SUITE_OR_SCENARIO.json... [--out R.json]");
  }
  const PlannerRegistry registry = RegistryWithPlugins(args, files);
  std::vector<Suite> suites;
  for (const std::string& f : files) {
    suites.push_back(LoadSuiteOrScenario(f, registry));
  }
  Suite suite = CombineSuites(std::move(suites));
  ApplyChanges(ReadChanges(args), &suite);
  RunOptions options = ReadOptions(args, command, argv, default_out);
  const bool quiet = args.Has("quiet");
  ProgressBar bar(quiet ? ProgressBar::Mode::kQuiet : ProgressBar::ForStderr());
  options.on_progress = [&bar](const RunProgress& p) { bar.Show(p); };

  const InterruptWatch interrupt;
  const RunResult result = RunSuite(suite, options, interrupt.cancelled());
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
  return 0;
}

}  // namespace

int RunRunCommand(const std::vector<std::string>& argv) {
  return Run("run", argv, {}, "reports/latest.json");
}

int RunMainJob(const std::vector<std::string>& argv) {
  return Run("run", argv, {"scenarios/suites/paper.json"},
             "reports/latest.json");
}

}  // namespace povbench
