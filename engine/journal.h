#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "report/episode_result.h"

namespace povbench {

// The journal beside a report (`R.json.partial.jsonl`): every finished
// episode is appended at once, one JSON line with the run's fingerprint,
// so that even a kill -9 loses nothing that finished.
std::string JournalPath(const std::string& report_path);

class Journal {
 public:
  // Opens (appending) the journal of the report at `report_path`, making
  // its folder. Throws InputError when it cannot.
  Journal(const std::string& report_path, std::string fingerprint);

  void Append(const EpisodeResult& episode);
  // Removes the journal once the report holds every episode.
  void Remove();

 private:
  std::string path_;
  std::string fingerprint_;
  std::ofstream out_;
};

// The episodes a run with `fingerprint` finished before, from the report at
// `report_path` and its journal (a line cut short by a kill is skipped: that
// episode runs again). Throws InputError when the report was made by
// another suite or other options, or as another shard (`shard`, "i/N").
std::vector<EpisodeResult> FinishedEpisodes(const std::string& report_path,
                                            const std::string& fingerprint,
                                            const std::string& shard);

}  // namespace povbench
