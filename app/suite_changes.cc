#include "app/suite_changes.h"

#include <algorithm>

#include "common/input_error.h"

namespace povbench {

void ApplyChanges(const SuiteChanges& changes, Suite* suite) {
  if (!changes.planners.empty()) {
    std::vector<PlannerVariant> kept;
    for (const std::string& name : changes.planners) {
      auto it =
          std::find_if(suite->planners.begin(), suite->planners.end(),
                       [&](const PlannerVariant& v) { return v.name == name; });
      if (it == suite->planners.end()) {
        std::string known;
        for (const PlannerVariant& v : suite->planners) {
          known += (known.empty() ? "" : ", ") + v.name;
        }
        throw InputError("povbench run", "--planners",
                         "no planner variant named \"" + name +
                             "\" (the suite has " + known + ")");
      }
      kept.push_back(*it);
    }
    suite->planners = std::move(kept);
  }
  if (changes.pairs > 0) {
    suite->overrides["episodes"]["pairs"] = changes.pairs;
    for (SuiteScenario& s : suite->scenarios) {
      s.document["episodes"]["pairs"] = changes.pairs;
      s.document.erase("pairs");  // Explicit pairs would ignore the count.
    }
  }
  if (changes.repeats > 0) {
    suite->overrides["episodes"]["repeats"] = changes.repeats;
    for (SuiteScenario& s : suite->scenarios) {
      s.document["episodes"]["repeats"] = changes.repeats;
    }
  }
  if (changes.seed) {
    suite->seed = *changes.seed;
  }
  if (changes.perturbation_seed) {
    suite->perturbation.seed = *changes.perturbation_seed;
  }
  if (changes.segmentation) {
    suite->segmentation = *changes.segmentation;
  }
  suite->record_trajectories =
      suite->record_trajectories || changes.record_trajectories;
}

}  // namespace povbench
