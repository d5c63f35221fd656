#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/gate.h"

namespace povbench {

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
          "(JSON, every key optional): success_drop 0.10, mcnemar_alpha "
          "0.05, spl_drop 0.05, collisions_increase 0, compute_p95_ratio "
          "1.5, compute_floor_ms 0.25, compute_clock \"cpu\" or \"wall\"; "
          "a negative value switches a rule off (README.md, CI gate).",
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
