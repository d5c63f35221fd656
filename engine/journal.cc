#include "engine/journal.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>

#include "common/input_error.h"
#include "common/json_node.h"
#include "report/report.h"

namespace povbench {

std::string JournalPath(const std::string& report_path) {
  return report_path + ".partial.jsonl";
}

Journal::Journal(const std::string& report_path, std::string fingerprint)
    : path_(JournalPath(report_path)), fingerprint_(std::move(fingerprint)) {
  const std::filesystem::path out(report_path);
  if (out.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(out.parent_path(), error);
  }
  out_.open(path_, std::ios::app);
  if (!out_) {
    throw InputError(path_, "", "cannot write the journal");
  }
}

void Journal::Append(const EpisodeResult& episode) {
  out_ << nlohmann::json{{"run_fingerprint", fingerprint_},
                         {"episode", ToJson(episode)}}
              .dump()
       << "\n";
  out_.flush();
  if (!out_) {
    throw InputError(
        path_, "",
        std::string("cannot append to the journal: ") + std::strerror(errno));
  }
}

void Journal::Remove() {
  out_.close();
  std::filesystem::remove(path_);
}

std::vector<EpisodeResult> FinishedEpisodes(const std::string& report_path,
                                            const std::string& fingerprint,
                                            const std::string& shard) {
  std::vector<EpisodeResult> done;
  std::set<std::string> keys;
  auto keep = [&](EpisodeResult e) {
    if (keys.insert(EpisodeKey(e)).second) {
      done.push_back(std::move(e));
    }
  };
  if (std::filesystem::exists(report_path)) {
    const Report previous = ReadReport(report_path);
    ExpectSameRun(previous, fingerprint, report_path,
                  "start afresh or write the report elsewhere");
    const std::string was = previous.context.value("shard", "1/1");
    if (was != shard) {
      throw InputError(report_path, "context.shard",
                       "holds shard " + was + ", not " + shard +
                           "; resume each shard into its own --out");
    }
    for (const EpisodeResult& e : previous.episodes) {
      keep(e);
    }
  }
  std::ifstream journal(JournalPath(report_path));
  std::string line;
  while (std::getline(journal, line)) {
    try {
      const nlohmann::json j = ParseJsonText(line, JournalPath(report_path));
      if (j.value("run_fingerprint", "") == fingerprint) {
        keep(EpisodeResultFromJson(j["episode"]));
      }
    } catch (const std::exception&) {
      // A line cut short by a kill: that episode runs again.
    }
  }
  return done;
}

}  // namespace povbench
