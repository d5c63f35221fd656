#include <cstdio>
#include <set>

#include "app/cli_args.h"
#include "app/commands.h"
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
      }};
  return spec;
}

int RunMergeCommand(const std::vector<std::string>& argv) {
  const CliArgs args(MergeCommandSpec(), argv);
  const auto out = args.Value("out");
  if (!out || args.positional().empty()) {
    args.FailUsage("usage: povbench merge --out R.json A.json B.json...");
  }
  std::vector<Report> parts;
  for (const std::string& f : args.positional()) {
    parts.push_back(ReadReport(f));
  }
  const std::string fingerprint = parts[0].context.value("run_fingerprint", "");
  Report merged;
  merged.context = parts[0].context;
  merged.context.erase("shard");
  std::set<std::string> keys;
  for (size_t i = 0; i < parts.size(); ++i) {
    ExpectSameRun(parts[i], fingerprint, args.positional()[i],
                  "only shards of one run merge (the first was " +
                      args.positional()[0] + ")");
    for (const EpisodeResult& e : parts[i].episodes) {
      if (keys.insert(EpisodeKey(e)).second) {
        merged.episodes.push_back(e);
      }
    }
  }
  Summarize(&merged);
  WriteReport(*out, merged);
  std::fprintf(stderr, "povbench: merged %zu reports, %zu episodes, into %s\n",
               parts.size(), merged.episodes.size(), out->c_str());
  return 0;
}

}  // namespace povbench
