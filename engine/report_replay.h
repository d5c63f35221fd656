#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/episode.h"
#include "engine/prepared_scenario.h"
#include "engine/suite.h"
#include "report/report.h"

namespace povbench {

// One start/goal pair (and trial) of a report, run again from the report's
// echo of its suite: runs are deterministic, so a failed episode replays
// straight from the report line that names it. What `povbench render`
// draws; the drawing is render/'s and app/'s.
class ReportReplay {
 public:
  // Reads nothing: `report` is the report of `file`, whose suite's planner
  // types `registry` must know. Throws InputError naming `file` when the
  // report has no such scenario, pair or trial.
  ReportReplay(Report report, std::string file, const PlannerRegistry& registry,
               const std::string& scenario, int pair, int repeat);

  const Suite& suite() const { return suite_; }
  const PreparedScenario& prepared() const { return prepared_; }
  const EpisodePair& pair() const { return prepared_.pairs[pair_]; }

  // The suite's variants of these names, in the suite's order (every
  // variant when `names` is empty). Throws InputError naming `place` when
  // a name is not a variant of the report.
  std::vector<const PlannerVariant*> Variants(
      const std::vector<std::string>& names, const std::string& place) const;

  // The episode of `variant` run again, with its trajectory; `on_tick`
  // sees every control tick.
  EpisodeResult Run(const PlannerVariant& variant,
                    const TickCallback& on_tick = nullptr) const;

  // The outcome the report holds for `planner`'s episode of this pair and
  // trial, if it holds one.
  std::optional<Outcome> RecordedOutcome(const std::string& planner) const;

 private:
  std::string file_;
  Report report_;
  Suite suite_;
  PreparedScenario prepared_;
  int pair_ = 0;  // Index into prepared_.pairs.
  int repeat_ = 0;
};

}  // namespace povbench
