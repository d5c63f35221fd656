#include "report/outcome.h"

#include <stdexcept>

namespace povbench {

const OutcomeDef& Describe(Outcome outcome) {
  for (const OutcomeDef& d : kOutcomes) {
    if (d.outcome == outcome) {
      return d;
    }
  }
  // Only Outcome::kCount, which no episode ends with.
  throw std::invalid_argument("not an outcome");
}

const char* OutcomeName(Outcome outcome) {
  // The names are string literals: their views end in a NUL.
  return Describe(outcome).name.data();
}

const OutcomeDef* FindOutcome(std::string_view name) {
  for (const OutcomeDef& d : kOutcomes) {
    if (d.name == name) {
      return &d;
    }
  }
  return nullptr;
}

Outcome OutcomeFromName(const std::string& name) {
  if (const OutcomeDef* d = FindOutcome(name)) {
    return d->outcome;
  }
  throw std::invalid_argument("unknown outcome \"" + name + "\"");
}

}  // namespace povbench
