#include <iostream>
#include <string>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/gate.h"

namespace povbench {

namespace {

// The rules file's keys with their defaults, from the table the reader
// uses: success_drop 0.1, ..., compute_clock "cpu" ("cpu" or "wall"), ...
std::string RuleKeysText() {
  const GateRules defaults;
  std::string text;
  for (const GateRuleKey& k : GateRuleKeys()) {
    text += (text.empty() ? "" : ", ") + std::string(k.key) + " " +
            k.value(defaults).dump();
    if (!k.takes.empty()) {
      text += " (" + std::string(k.takes) + ")";
    }
  }
  return text;
}

}  // namespace

const CommandSpec& GateCommandSpec() {
  static const CommandSpec spec{
      .name = "gate",
      .usage = {"gate --baseline B.json R.json [--rules G.json]"},
      .summary =
          "exit 1 when report R regresses against baseline B beyond "
          "the rules, or lacks rows, pairs or trials of B",
      .details =
          "Every check prints as a table, failures first. R must hold every "
          "(scenario, planner) row of B with at least B's pairs and trials "
          "a pair; a missing row or fewer pairs fails the gate. Rules "
          "(JSON, every key optional): " +
          RuleKeysText() +
          "; a negative value switches a rule off (README.md, CI gate).",
      .options = {
          {.name = "baseline",
           .value_name = "B.json",
           .help = "the report to compare against (required)"},
          {.name = "rules",
           .value_name = "G.json",
           .default_text = "the built-in limits above",
           .help = "the limits"},
      }};
  return spec;
}

int RunGateCommand(const std::vector<std::string>& argv) {
  const CliArgs args(GateCommandSpec(), argv);
  const auto baseline = args.Value("baseline");
  if (!baseline || args.positional().size() != 1) {
    args.FailUsage();
  }
  const GateRules rules =
      args.Has("rules") ? ReadGateRules(*args.Value("rules")) : GateRules{};
  const Report before = ReadReport(*baseline);
  const Report now = ReadReport(args.positional()[0]);
  const GateResult result = Gate(before, now, rules, args.positional()[0]);
  std::cout << FormatGate(result);
  return result.passed ? 0 : 1;
}

}  // namespace povbench
