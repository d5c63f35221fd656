#include <cstdio>
#include <filesystem>
#include <map>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/output_path.h"
#include "common/input_error.h"
#include "common/output_lock.h"
#include "report/report.h"

namespace povbench {

const CommandSpec& MergeCommandSpec() {
  static const CommandSpec spec{
      .name = "merge",
      .usage = {"merge --out R.json A.json B.json..."},
      .summary = "join the reports of shards (--shard i/N) of one run",
      .details =
          "Only shards of the same run (the same run_fingerprint) "
          "merge; an episode in several shards counts once.",
      .options = {
          {.name = "out",
           .value_name = "R.json",
           .help = "the merged report to write (required)"},
          {.name = "compact-trajectories",
           .takes_value = false,
           .help = "write trajectories as `trajectory_d2` (1 mm, a third "
                   "of the bytes; docs/formats.md) instead of `trajectory`"},
      }};
  return spec;
}

int RunMergeCommand(const std::vector<std::string>& argv) {
  const CliArgs args(MergeCommandSpec(), argv);
  const auto out = args.Value("out");
  if (!out || args.positional().empty()) {
    args.FailUsage();
  }
  CheckOutputPath(*out, args.positional());
  const std::vector<std::string>& files = args.positional();
  for (size_t i = 0; i < files.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      std::error_code error;
      if (std::filesystem::equivalent(files[i], files[j], error)) {
        args.Fail("arguments", files[i] + " is given twice");
      }
    }
  }
  const OutputLock lock(*out, "povbench merge");
  std::vector<Report> parts;
  for (const std::string& f : args.positional()) {
    parts.push_back(ReadReport(f));
  }
  const std::string fingerprint = parts[0].context.value("run_fingerprint", "");
  Report merged;
  merged.context = parts[0].context;
  merged.context.erase("shard");
  // Each episode's first copy and the file it came from: a second copy is
  // dropped when identical (shards that overlap), refused when not.
  std::map<std::string, std::pair<nlohmann::json, size_t>> seen;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& file = args.positional()[i];
    ExpectSameRun(parts[i], fingerprint, file,
                  "only shards of one run merge (the first was " +
                      args.positional()[0] + ")");
    for (size_t k = 0; k < parts[i].episodes.size(); ++k) {
      const EpisodeResult& e = parts[i].episodes[k];
      nlohmann::json copy = ToJson(e);
      const auto [it, first] =
          seen.try_emplace(EpisodeKey(e), std::move(copy), i);
      if (first) {
        merged.episodes.push_back(e);
      } else if (it->second.first != ToJson(e)) {
        throw InputError(file, "episodes[" + std::to_string(k) + "]",
                         "episode " + e.scenario + ":" +
                             std::to_string(e.pair) + ":" + e.planner +
                             " (repeat " + std::to_string(e.repeat) +
                             ") differs from its " + "copy in " +
                             args.positional()[it->second.second] +
                             "; merge shards of one run, each once");
      }
    }
  }
  Summarize(&merged);
  WriteReport(*out, merged,
              args.Has("compact-trajectories")
                  ? TrajectoryForm::kSecondDifferences
                  : TrajectoryForm::kSamples);
  std::fprintf(stderr, "povbench: merged %zu reports, %zu episodes, into %s\n",
               parts.size(), merged.episodes.size(), out->c_str());
  return 0;
}

}  // namespace povbench
