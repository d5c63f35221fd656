#include "engine/suite_changes.h"

#include <algorithm>

#include "common/input_error.h"

namespace povbench {

namespace {

// "PLANNER.KEY=VALUE" into its three parts; VALUE as JSON when it reads
// as JSON (0.8, true), else as a string (a choice: "variant=pog").
void SetParam(const std::string& text, const SuiteChanges::Source& source,
              Suite* suite) {
  const size_t dot = text.find('.');
  const size_t eq = text.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot == 0 ||
      eq < dot + 2) {
    throw InputError(source.caller, source.param,
                     "expected PLANNER.KEY=VALUE, got \"" + text + "\"");
  }
  const std::string planner = text.substr(0, dot);
  const std::string key = text.substr(dot + 1, eq - dot - 1);
  const std::string raw = text.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(raw, nullptr, false);
  if (value.is_discarded() || value.is_object() || value.is_array()) {
    value = raw;
  }
  bool found = false;
  std::string known;
  for (PlannerVariant& v : suite->planners) {
    known += (known.empty() ? "" : ", ") + v.name + " (" + v.type + ")";
    if (v.name != planner && v.type != planner) {
      continue;
    }
    found = true;
    v.params[key] = value;
    v.values = ResolveParams(v.info->params, v.params, source.caller,
                             source.param + " " + v.name);
  }
  if (!found) {
    throw InputError(source.caller, source.param + " " + text,
                     "no planner variant or type \"" + planner +
                         "\" in the suite (it has " + known + ")");
  }
}

}  // namespace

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
        throw InputError(changes.source.caller, changes.source.planners,
                         "no planner variant named \"" + name +
                             "\" (the suite has " + known + ")");
      }
      kept.push_back(*it);
    }
    suite->planners = std::move(kept);
  }
  for (const std::string& param : changes.params) {
    SetParam(param, changes.source, suite);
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
