#include <iomanip>
#include <iostream>
#include <iterator>

#include "app/cli_args.h"
#include "app/commands.h"
#include "common/fixed_text.h"
#include "common/input_error.h"
#include "report/report.h"
#include "world/import/gazebo_import.h"
#include "world/scenario/scenario.h"
#include "world/scenario/scenario_format.h"
#include "world/sim/pairs.h"
#include "world/sim/shortest_path.h"

namespace povbench {

namespace {

std::string ObstacleClass(const CliArgs& args, const std::string& option) {
  const std::string name = args.Get(option);
  const auto id = FindClassId(name);
  if (!id || *id == kSkyClass) {
    args.Fail("--" + option, "unknown obstacle class \"" + name +
                                 "\" (known: " + KnownClassNames() +
                                 ", not sky)");
  }
  return name;
}

std::string SkippedSummary(const GazeboImport& imported) {
  std::string out;
  for (const auto& [what, count] : imported.skipped) {
    out += (out.empty() ? "" : ", ") + what + ": " + std::to_string(count);
  }
  return out.empty() ? "nothing" : out;
}

}  // namespace

const CommandSpec& ImportCommandSpec() {
  static const CommandSpec spec{
      .name = "import",
      .usage = {"import WORLD.world [--barn] [--path path_N.npy] --out "
                "SCENARIO.json [OPTIONS]"},
      .summary =
          "a scenario from a Gazebo (SDF) world's static cylinders "
          "and boxes",
      .details =
          "With --barn, BARN's start, goal, 1 m success radius and "
          "100 s limit are added (scenarios/barn/README.md).",
      .options = {
          {.name = "out",
           .value_name = "SCENARIO.json",
           .help = "the scenario to write (required)"},
          {.name = "barn",
           .takes_value = false,
           .help = "the world is a BARN world: add BARN's pair and limits"},
          {.name = "path",
           .value_name = "path_N.npy",
           .help = "BARN's reference path, for the BARN score (needs --barn)"},
          {.name = "name",
           .value_name = "NAME",
           .default_text = "the world's file name",
           .help = "the scenario's name"},
          {.name = "cylinder-class",
           .value_name = "CLASS",
           .default_value = GazeboImportOptions{}.cylinder_class,
           .help = "the semantic class of cylinders"},
          {.name = "box-class",
           .value_name = "CLASS",
           .default_value = GazeboImportOptions{}.box_class,
           .help = "the semantic class of boxes"},
          {.name = "margin",
           .value_name = "M",
           .default_value = Fixed(GazeboImportOptions{}.margin, 1),
           .help = "free space kept between the arena's walls and every "
                   "obstacle, start and goal, in metres"},
      }};
  return spec;
}

int RunImportCommand(const std::vector<std::string>& argv) {
  const CliArgs args(ImportCommandSpec(), argv);
  if (args.positional().size() != 1) {
    args.FailUsage();
  }
  const auto out = args.Value("out");
  if (!out) {
    args.Fail("--out", "is required");
  }
  if (args.Has("path") && !args.Has("barn")) {
    args.Fail("--path", "a BARN reference path needs --barn");
  }
  const std::string world = args.positional()[0];
  GazeboImportOptions options;
  options.name = args.Value("name").value_or("");
  options.cylinder_class = ObstacleClass(args, "cylinder-class");
  options.box_class = ObstacleClass(args, "box-class");
  if (args.Has("margin")) {
    options.margin = args.Numbers("margin", 1)[0];
    if (!(options.margin > 0.0)) {
      args.Fail("--margin", "must be > 0");
    }
  }
  options.barn = args.Has("barn");
  if (const auto path = args.Value("path")) {
    options.barn_reference_length_m =
        BarnReferenceLength(ReadNpy(*path), *path);
  }

  const GazeboImport imported = ImportGazeboWorld(world, options);
  // Never write a scenario that povbench would refuse: read it back as a
  // scenario and, for BARN, check that the robot can reach the goal.
  const nlohmann::json document =
      nlohmann::json::parse(imported.scenario.dump());
  const Scenario scenario = ParseScenario(document, *out);
  if (!scenario.pairs.empty()) {
    const ShortestPathPlanner planner(scenario,
                                      scenario.robot.InscribedRadius());
    MakePairs(scenario, planner);
  }
  WriteFileAtomically(*out, FormatScenario(imported.scenario));

  std::cerr << "imported " << imported.cylinders << " cylinders and "
            << imported.boxes << " boxes from " << world
            << "; skipped: " << SkippedSummary(imported) << "\n";
  if (options.barn_reference_length_m) {
    std::cerr << "BARN reference length " << std::setprecision(9)
              << *options.barn_reference_length_m << " m\n";
  }
  std::cout << "wrote " << *out << "\n";
  return 0;
}

}  // namespace povbench
