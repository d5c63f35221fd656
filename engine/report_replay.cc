#include "engine/report_replay.h"

#include <algorithm>
#include <utility>

#include "common/input_error.h"

namespace povbench {

ReportReplay::ReportReplay(Report report, std::string file,
                           const PlannerRegistry& registry,
                           const std::string& scenario, int pair, int repeat)
    : file_(std::move(file)),
      report_(std::move(report)),
      suite_(SuiteFromReport(report_.context, file_, registry)),
      repeat_(repeat) {
  const SuiteScenario* found = nullptr;
  for (const SuiteScenario& s : suite_.scenarios) {
    if (s.document.value("name", "") == scenario) {
      found = &s;
    }
  }
  if (found == nullptr) {
    throw InputError(file_, "--episode",
                     "the report has no scenario \"" + scenario + "\"");
  }
  prepared_ = PrepareScenario(*found, suite_.seed);
  pair_ = -1;
  for (size_t i = 0; i < prepared_.pairs.size(); ++i) {
    if (prepared_.pairs[i].index == pair) {
      pair_ = static_cast<int>(i);
    }
  }
  if (pair_ < 0) {
    throw InputError(
        file_, "--episode",
        "scenario " + scenario + " has no pair " + std::to_string(pair));
  }
  const int repeats = prepared_.scenario.episodes.repeats;
  if (repeat < 0 || repeat >= repeats) {
    throw InputError(file_, "--repeat",
                     "scenario " + scenario + " runs repeats 0.." +
                         std::to_string(repeats - 1) + ", not " +
                         std::to_string(repeat));
  }
}

std::vector<const PlannerVariant*> ReportReplay::Variants(
    const std::vector<std::string>& names, const std::string& place) const {
  std::vector<const PlannerVariant*> out;
  for (const PlannerVariant& v : suite_.planners) {
    if (names.empty() ||
        std::find(names.begin(), names.end(), v.name) != names.end()) {
      out.push_back(&v);
    }
  }
  if (out.empty() || (!names.empty() && out.size() != names.size())) {
    throw InputError(file_, place,
                     "the report has no planner variant of those names");
  }
  return out;
}

EpisodeResult ReportReplay::Run(const PlannerVariant& variant,
                                const TickCallback& on_tick) const {
  EpisodeSetup setup =
      MakeEpisodeSetup(suite_, prepared_, pair_, repeat_, variant);
  setup.record_trajectory = true;
  auto planner = variant.info->create(variant.values,
                                      MakePlannerContext(prepared_.scenario));
  return RunEpisode(setup, *planner, on_tick);
}

std::optional<Outcome> ReportReplay::RecordedOutcome(
    const std::string& planner) const {
  const EpisodePair& p = pair();
  for (const EpisodeResult& e : report_.episodes) {
    if (e.scenario == prepared_.scenario.name && e.pair == p.index &&
        e.repeat == repeat_ && e.planner == planner) {
      return e.outcome;
    }
  }
  return std::nullopt;
}

}  // namespace povbench
