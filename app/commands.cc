#include "app/commands.h"

#include <functional>
#include <iostream>
#include <map>

#include "common/input_error.h"

namespace povbench {

namespace {

struct Command {
  std::function<int(const std::vector<std::string>&)> run;
  std::string summary;
};

const std::map<std::string, Command>& Commands() {
  static const std::map<std::string, Command> commands = {
      {"render",
       {RunRenderCommand,
        "render map|tick|video R.json --episode SCENARIO:PAIR[:PLANNER] --out "
        "FILE\n"
        "      [--planners a,b] [--tick T]; render scenario S.json [--pair K] "
        "--out F\n"
        "      maps with trajectories, planning images, episode videos"}},
      {"run",
       {RunRunCommand,
        "run FILE... [--out R.json] [--jobs N] [--planners a,b] [--pairs N]\n"
        "      [--repeats K] [--seed S] [--perturbation-seed P]\n"
        "      [--segmentation SPEC] [--shard i/N] [--resume]\n"
        "      [--plugin lib.so] [--python module:Class] [--trajectories]\n"
        "      [--quiet]\n"
        "      run suites or scenarios (scenarios alone run every planner)"}},
      {"export",
       {RunExportCommand,
        "export --barn R.json [--planner P] [--out results.txt]\n"
        "      a report of BARN worlds as the lines BARN's report_test.py "
        "reads\n"
        "      (world succeeded collided timeout time metric) and its "
        "summary line"}},
      {"gate",
       {RunGateCommand,
        "gate --baseline B.json R.json [--rules G.json]\n"
        "      exit 1 when R regresses against B beyond the rules"}},
      {"import",
       {RunImportCommand,
        "import WORLD.world [--barn] [--path path_N.npy] --out SCENARIO.json\n"
        "      [--name NAME] [--cylinder-class C] [--box-class C] [--margin "
        "M]\n"
        "      a scenario from a Gazebo world's static cylinders and boxes"}},
      {"import-barn",
       {RunImportBarnCommand,
        "import-barn BARN_CHECKOUT --out DIR\n"
        "      every BARN world of a checkout of the challenge's repository "
        "as a\n"
        "      scenario, and the suites barn-test.json (its test protocol) "
        "and\n"
        "      barn-all.json"}},
      {"merge",
       {RunMergeCommand, "merge --out R.json A.json B.json...   join shards"}},
      {"planners",
       {RunPlannersCommand,
        "planners [--plugin lib.so] [--python module:Class] [--json]\n"
        "      planners and their parameters"}},
      {"power",
       {RunPowerCommand,
        "power R.json [--effect D] [--alpha A] [--power P] [--format "
        "md|csv|json]\n"
        "      start/goal pairs needed to detect each two planners' "
        "difference in\n"
        "      success rate (defaults: observed difference, alpha 0.05 "
        "two-sided,\n"
        "      power 0.80): n = ceil(((z(1-A/2) + z(P)) * s_d / effect)^2), "
        "s_d the\n"
        "      sd over pairs of the per-pair success-rate differences (paired "
        "normal\n"
        "      approximation; K trials a pair); docs/power.md"}},
      {"table",
       {RunTableCommand,
        "table R.json... [--format md|csv|latex] [--layout long|wide]\n"
        "      comparison tables (several reports side by side)"}},
      {"view",
       {RunViewCommand,
        "view SCENARIO.json (--pose x,y,yaw | --pair K) --out DIR\n      the "
        "camera's images and the laser scan at a pose or at the start of pair "
        "K"}},
  };
  return commands;
}

void PrintUsage(std::ostream& out) {
  out << "usage: povbench [COMMAND ...]\n\n"
         "With no command: the paper suite (scenarios/suites/paper.json),\n"
         "report to reports/latest.json, table on stdout.\n\ncommands:\n";
  for (const auto& [name, command] : Commands()) {
    out << "  " << command.summary << "\n";
  }
}

}  // namespace

int RunCommand(const std::vector<std::string>& args) {
  if (args.empty() || (args[0].rfind("--", 0) == 0 && args[0] != "--help")) {
    // No command: the main job (options, if any, are run's).
    return RunMainJob(args);
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintUsage(std::cout);
    return 0;
  }
  const auto it = Commands().find(args[0]);
  if (it == Commands().end()) {
    throw InputError("povbench", args[0],
                     "unknown command (see povbench --help)");
  }
  return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace povbench
