#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/suite.h"

namespace povbench {

// The command line's changes to a suite, applied before it runs (so the
// report's echo shows them): planner filter, pairs, repeats, seeds,
// segmentation.
struct SuiteChanges {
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
// Throws InputError naming the option (an unknown variant, say).
void ApplyChanges(const SuiteChanges& changes, Suite* suite);

}  // namespace povbench
