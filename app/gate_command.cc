#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/gate.h"

namespace povbench {

int RunGateCommand(const std::vector<std::string>& argv) {
  const CliArgs args("gate", argv, {{"baseline"}, {"rules"}});
  const auto baseline = args.Value("baseline");
  if (!baseline || args.positional().size() != 1) {
    args.Fail("arguments",
              "usage: povbench gate --baseline B.json R.json [--rules G.json]");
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
