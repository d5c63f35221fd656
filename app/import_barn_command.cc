#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "common/input_error.h"
#include "planners/registry/registry.h"
#include "report/report.h"
#include "world/import/gazebo_import.h"
#include "world/import/npy.h"
#include "world/scenario/scenario.h"
#include "world/scenario/scenario_format.h"

namespace povbench {

namespace {

namespace fs = std::filesystem;

// Where a checkout of the BARN challenge's repository keeps world N.
fs::path BarnWorldFile(const fs::path& checkout, int n) {
  return checkout / "jackal_helper/worlds/BARN" /
         ("world_" + std::to_string(n) + ".world");
}
fs::path BarnPathFile(const fs::path& checkout, int n) {
  return checkout / "jackal_helper/worlds/BARN/path_files" /
         ("path_" + std::to_string(n) + ".npy");
}

// Every built-in planner a bare scenario runs (the registry's default
// variants), BARN's own baseline, the nav-stack, first: a new planner or
// variant joins BARN's suites as it joins the registry.
nlohmann::ordered_json AllPlanners() {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  std::vector<nlohmann::ordered_json> entries;
  for (const PlannerInfo& info : registry.planners()) {
    for (const VariantSpec& v : info.DefaultVariants()) {
      if (v.in_bare_runs) {
        entries.push_back({{"name", v.name}, {"type", info.type}});
      }
    }
  }
  std::stable_partition(
      entries.begin(), entries.end(),
      [](const nlohmann::ordered_json& p) { return p["type"] == "navstack"; });
  return entries;
}

std::string BarnSuite(const std::string& name, const std::string& description,
                      const std::vector<int>& worlds) {
  nlohmann::ordered_json suite;
  suite["schema"] = "povbench.suite/1";
  suite["name"] = name;
  suite["description"] = description;
  nlohmann::ordered_json scenarios = nlohmann::ordered_json::array();
  for (int n : worlds) {
    scenarios.push_back("world_" + std::to_string(n) + ".json");
  }
  suite["scenarios"] = scenarios;
  suite["planners"] = AllPlanners();
  suite["segmentation"] = {{"model", "perfect"}};
  suite["repeats"] = kBarnTestRepeats;
  return suite.dump(2) + "\n";
}

std::string JoinNumbers(const std::vector<int>& numbers) {
  std::string out;
  for (int n : numbers) {
    out += (out.empty() ? "" : ", ") + std::to_string(n);
  }
  return out;
}

// World N of the checkout as a scenario file in `out`.
void ImportWorld(const fs::path& checkout, int n, const fs::path& out) {
  GazeboImportOptions options;
  options.name = "barn_" + std::to_string(n);
  options.barn = true;
  const std::string path = BarnPathFile(checkout, n).string();
  options.barn_reference_length_m = BarnReferenceLength(ReadNpy(path), path);
  const GazeboImport imported =
      ImportGazeboWorld(BarnWorldFile(checkout, n).string(), options);
  const fs::path file = out / ("world_" + std::to_string(n) + ".json");
  // Never write a scenario that povbench would refuse.
  ParseScenario(nlohmann::json::parse(imported.scenario.dump()), file.string());
  WriteFileAtomically(file.string(), FormatScenario(imported.scenario));
}

}  // namespace

const CommandSpec& ImportBarnCommandSpec() {
  static const CommandSpec spec{
      .name = "import-barn",
      .usage = {"import-barn BARN_CHECKOUT --out DIR"},
      .summary =
          "every BARN world of a checkout of the challenge's repository as a "
          "scenario, and the suites barn-test.json (its test protocol) and "
          "barn-all.json",
      .details =
          "BARN_CHECKOUT holds jackal_helper/worlds/BARN/world_N.world and "
          "path_files/path_N.npy; worlds missing from it are named on one "
          "line and the suites hold those present.",
      .options = {
          {.name = "out",
           .value_name = "DIR",
           .help = "the folder to write the scenarios and suites to "
                   "(required)"},
      }};
  return spec;
}

int RunImportBarnCommand(const std::vector<std::string>& argv) {
  const CliArgs args(ImportBarnCommandSpec(), argv);
  if (args.positional().size() != 1 || !args.Has("out")) {
    args.FailUsage();
  }
  const fs::path checkout = args.positional()[0];
  const fs::path out = *args.Value("out");
  if (!fs::is_directory(checkout / "jackal_helper/worlds/BARN")) {
    throw InputError(checkout.string(), "jackal_helper/worlds/BARN",
                     "not a checkout of the BARN challenge (no such folder)");
  }
  std::vector<int> present, missing;
  for (int n = 0; n < kBarnWorlds; ++n) {
    const bool here = fs::is_regular_file(BarnWorldFile(checkout, n)) &&
                      fs::is_regular_file(BarnPathFile(checkout, n));
    (here ? present : missing).push_back(n);
  }
  if (present.empty()) {
    throw InputError(checkout.string(), "jackal_helper/worlds/BARN",
                     "no world_N.world with its path_files/path_N.npy");
  }
  std::error_code error;
  fs::create_directories(out, error);
  if (error) {
    throw InputError(out.string(), "", "cannot create directory");
  }
  std::vector<int> test;
  for (int n : present) {
    ImportWorld(checkout, n, out);
    if (n % kBarnTestStride == 0) {
      test.push_back(n);
    }
  }
  const std::string protocol =
      "BARN's protocol: start and goal, 1 m goal tolerance, 100 s, no stuck "
      "rule, the Jackal's limits at 20 Hz; " +
      std::to_string(kBarnTestRepeats) + " trials a world";
  WriteFileAtomically(
      (out / "barn-test.json").string(),
      BarnSuite("barn-test",
                "BARN's test protocol (its test.sh: worlds 0, 6, ..., 294) "
                "on the " +
                    std::to_string(test.size()) +
                    " of its test worlds imported; " + protocol,
                test));
  WriteFileAtomically(
      (out / "barn-all.json").string(),
      BarnSuite("barn-all",
                "Every BARN world imported (" + std::to_string(present.size()) +
                    "); " + protocol,
                present));
  if (!missing.empty()) {
    std::cerr << "missing from " << checkout.string()
              << " (no world or path): " << missing.size()
              << " worlds: " << JoinNumbers(missing) << "\n";
  }
  std::cout << "wrote " << present.size() << " scenarios, "
            << (out / "barn-test.json").string() << " (" << test.size()
            << " test worlds) and " << (out / "barn-all.json").string() << "\n";
  return 0;
}

}  // namespace povbench
