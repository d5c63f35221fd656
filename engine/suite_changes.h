#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/suite.h"

namespace povbench {

// Changes to a suite asked for where it is run (`povbench run`'s options,
// `povbench.run`'s keyword arguments), applied before it runs (so the
// report's echo shows them): planner filter, parameters, pairs, repeats,
// seeds, segmentation.
struct SuiteChanges {
  // Where the changes came from, for error messages: the caller and how it
  // names the planner filter and the parameters.
  struct Source {
    std::string caller = "povbench run";
    std::string planners = "--planners";
    std::string param = "--param";
  };
  Source source;
  std::vector<std::string> planners;  // Variant names to keep; empty: all.
  // --param PLANNER.KEY=VALUE, in order: PLANNER is a variant name or a
  // planner type (then every variant of it).
  std::vector<std::string> params;
  int pairs = 0;    // 0: as the scenarios say.
  int repeats = 0;  // 0: as the scenarios say.
  std::optional<uint64_t> seed;
  std::optional<uint64_t> perturbation_seed;
  std::optional<SegmentationSpec> segmentation;
  bool record_trajectories = false;
};
// Throws InputError naming the source's option (an unknown variant, say).
void ApplyChanges(const SuiteChanges& changes, Suite* suite);

}  // namespace povbench
