#include "report/completeness.h"

#include <string_view>

namespace povbench {

namespace {

// A scenario's trials a pair: the suite's override, else the scenario's
// own, else one.
int RepeatsOf(const nlohmann::json& suite, const nlohmann::json& document) {
  const nlohmann::json* episodes = nullptr;
  if (suite.contains("overrides") && suite["overrides"].contains("episodes") &&
      suite["overrides"]["episodes"].contains("repeats")) {
    episodes = &suite["overrides"]["episodes"];
  } else if (document.contains("episodes") &&
             document["episodes"].contains("repeats")) {
    episodes = &document["episodes"];
  }
  if (episodes == nullptr || !(*episodes)["repeats"].is_number_integer()) {
    return 1;
  }
  return (*episodes)["repeats"].get<int>();
}

// Each scenario's trials a pair, by name, from the suite's echo.
std::map<std::string, int> RepeatsByScenario(const nlohmann::json& suite) {
  std::map<std::string, int> repeats;
  if (!suite.contains("scenarios") || !suite["scenarios"].is_array()) {
    return repeats;
  }
  for (const nlohmann::json& s : suite["scenarios"]) {
    if (s.contains("document") && s["document"].contains("name") &&
        s["document"]["name"].is_string()) {
      repeats[s["document"]["name"].get<std::string>()] =
          RepeatsOf(suite, s["document"]);
    }
  }
  return repeats;
}

bool IsStringArray(const nlohmann::json& context, std::string_view a,
                   std::string_view b) {
  if (!context.contains(a) || !context[a].contains(b) ||
      !context[a][b].is_array()) {
    return false;
  }
  for (const nlohmann::json& x : context[a][b]) {
    if (!x.is_string()) {
      return false;
    }
  }
  return true;
}

}  // namespace

int Completeness::ExpectedIn(const SummaryRow& row) const {
  if (!known) {
    return 0;
  }
  const auto it = per_row.find({row.scenario, row.planner});
  return it == per_row.end() ? 0 : it->second;
}

Completeness CompletenessOf(const Report& report) {
  Completeness c;
  c.present = static_cast<int>(report.episodes.size());
  const nlohmann::json& context = report.context;
  if (context.value("shard", std::string("1/1")) != "1/1" ||
      !IsStringArray(context, "order", "scenarios") ||
      !IsStringArray(context, "order", "planners") ||
      !context.contains("scenarios") || !context.contains("suite")) {
    return c;
  }
  const std::map<std::string, int> repeats =
      RepeatsByScenario(context["suite"]);
  for (const nlohmann::json& name : context["order"]["scenarios"]) {
    const std::string scenario = name.get<std::string>();
    const auto prepared = context["scenarios"].find(scenario);
    const auto trials = repeats.find(scenario);
    if (prepared == context["scenarios"].end() ||
        !prepared->contains("pairs") || !(*prepared)["pairs"].is_array() ||
        trials == repeats.end()) {
      return Completeness{.present = c.present};
    }
    const int episodes =
        static_cast<int>((*prepared)["pairs"].size()) * trials->second;
    for (const nlohmann::json& planner : context["order"]["planners"]) {
      c.per_row[{scenario, planner.get<std::string>()}] = episodes;
      c.per_row[{"all", planner.get<std::string>()}] += episodes;
      c.expected += episodes;
    }
  }
  c.known = true;
  return c;
}

std::string PartialNote(const Completeness& completeness) {
  if (!completeness.partial()) {
    return "";
  }
  return "partial: " + std::to_string(completeness.present) + " of " +
         std::to_string(completeness.expected) +
         " episodes (the run did not finish; `povbench run --resume` with "
         "the same --out completes it); rows marked \"n of N\" miss "
         "episodes";
}

}  // namespace povbench
