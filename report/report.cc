#include "report/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "common/input_error.h"
#include "common/json_node.h"
#include "report/stats.h"
#include <unistd.h>

namespace povbench {

std::string EpisodeKey(const std::string& scenario, int pair,
                       const std::string& planner, int repeat) {
  return scenario + "\x1f" + std::to_string(pair) + "\x1f" + planner + "\x1f" +
         std::to_string(repeat);
}

std::string EpisodeKey(const EpisodeResult& e) {
  return EpisodeKey(e.scenario, e.pair, e.planner, e.repeat);
}

std::string PairKey(const std::string& scenario, int pair) {
  return scenario + "\x1f" + std::to_string(pair);
}

std::string PairKey(const EpisodeResult& e) {
  return PairKey(e.scenario, e.pair);
}

std::string TrialKey(const EpisodeResult& e) {
  return PairKey(e.scenario, e.pair) + "\x1f" + std::to_string(e.repeat);
}

void ExpectSameRun(const Report& report, const std::string& fingerprint,
                   const std::string& file, const std::string& advice) {
  const std::string theirs = report.context.value("run_fingerprint", "");
  if (theirs != fingerprint) {
    throw InputError(file, "context.run_fingerprint",
                     "made by another suite or other options (fingerprint " +
                         theirs + ", expected " + fingerprint + "); " + advice);
  }
}

double SummaryRow::Metric(std::string_view key) const {
  const auto it = metrics.find(key);
  return it == metrics.end() ? 0.0 : it->second;
}

}  // namespace povbench
