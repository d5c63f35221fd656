#include <cstdio>
#include <set>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/report.h"

namespace povbench {

int RunMergeCommand(const std::vector<std::string>& argv) {
  const CliArgs args("merge", argv, {{"out"}});
  const auto out = args.Value("out");
  if (!out || args.positional().empty()) {
    args.Fail("arguments",
              "usage: povbench merge --out R.json A.json B.json...");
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
