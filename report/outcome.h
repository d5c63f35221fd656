#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace povbench {

// How an episode ended (docs/formats.md, episodes). Every outcome has one
// row in kOutcomes below, which the compiler checks.
enum class Outcome {
  kSuccess,
  kCollision,
  kTimeout,
  kStuck,
  kPlannerError,
  kPlannerTimeout,  // A wall-clock limit (the suite's `limits`) was passed.
  kCount            // Not an outcome: how many there are, for the checks.
};

// How an outcome ends an episode stepped from Python (povbench.Env, after
// Gymnasium): `terminated` by what the robot or planner did, `truncated`
// by a cutoff from outside (a limit of simulated or wall-clock time).
enum class EnvEnd { kTerminated, kTruncated };

struct OutcomeDef {
  Outcome outcome;
  std::string_view name;   // In reports and in Python.
  std::string_view label;  // The header of its count in comparison tables.
  EnvEnd env_end;
  // Whether the tables always show its count; else only when a row has it
  // (a wall-clock limit ends episodes only in runs that set `limits`).
  bool always_counted;
};

// The one list of outcomes, in the order of the tables' outcome columns.
// Reports (episode_result.cc), tables (long_table.cc), the Python module
// (python/bind_outcomes.cc, for povbench.Env) and the schema's test read it.
inline constexpr std::array<OutcomeDef, 6> kOutcomes = {{
    {Outcome::kSuccess, "success", "Reached", EnvEnd::kTerminated, true},
    {Outcome::kCollision, "collision", "Collided", EnvEnd::kTerminated, true},
    {Outcome::kStuck, "stuck", "Stuck", EnvEnd::kTerminated, true},
    {Outcome::kTimeout, "timeout", "Timed out", EnvEnd::kTruncated, true},
    {Outcome::kPlannerError, "planner_error", "Planner error",
     EnvEnd::kTerminated, true},
    {Outcome::kPlannerTimeout, "planner_timeout", "Planner timeout",
     EnvEnd::kTruncated, false},
}};

// Every enumerator has exactly one row, and no two rows share a name: an
// outcome added to the enum without its row does not compile.
constexpr bool OutcomeTableIsComplete() {
  if (kOutcomes.size() != static_cast<size_t>(Outcome::kCount)) {
    return false;
  }
  for (size_t i = 0; i < kOutcomes.size(); ++i) {
    for (size_t j = i + 1; j < kOutcomes.size(); ++j) {
      if (kOutcomes[i].outcome == kOutcomes[j].outcome ||
          kOutcomes[i].name == kOutcomes[j].name) {
        return false;
      }
    }
  }
  return true;
}
static_assert(OutcomeTableIsComplete(),
              "kOutcomes needs one row per Outcome, each with its own name");

const OutcomeDef& Describe(Outcome outcome);
const char* OutcomeName(Outcome outcome);
// nullptr for a name no outcome has.
const OutcomeDef* FindOutcome(std::string_view name);
// Throws std::invalid_argument for an unknown name.
Outcome OutcomeFromName(const std::string& name);

}  // namespace povbench
