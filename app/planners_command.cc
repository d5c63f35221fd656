#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/data_paths.h"
#include "app/did_you_mean.h"
#include "app/plugins.h"
#include "engine/suite.h"

namespace povbench {

namespace {

// The suite files of --suite (by default the paper suite, when it is
// found), resolved as `run` resolves them.
std::vector<std::string> SuiteFiles(const CliArgs& args) {
  std::vector<std::string> files = args.Values("suite");
  if (files.empty()) {
    files.push_back(DefaultDataPath("scenarios/suites/paper.json"));
  }
  for (std::string& file : files) {
    file = InputPath(file);
  }
  return files;
}

// The variants of those suites: each name with its type and the
// parameters it changes.
void PrintVariants(const CliArgs& args, const PlannerRegistry& registry) {
  for (const std::string& file : SuiteFiles(args)) {
    const Suite suite = LoadSuiteOrScenario(file, registry);
    std::cout << "variants of " << file
              << " (the names --planners, --param and reports use):\n";
    for (const PlannerVariant& v : suite.planners) {
      std::cout << "  " << v.name << "  type " << v.type;
      if (!v.params.empty()) {
        std::cout << ", " << v.params.dump();
      }
      std::cout << "\n";
    }
    std::cout << "\n";
  }
}

}  // namespace

const CommandSpec& PlannersCommandSpec() {
  static const CommandSpec spec{
      .name = "planners",
      .usage =
          {"planners [NAME...] [--plugin LIB.so] [--suite S.json] [--json]"},
      .summary =
          "the planner types with their parameters, and the suites' "
          "planner variants",
      .details =
          "A type (povnav, idwa, dwa) is an implementation; a variant "
          "(povnav+, i-dwa, dwa-full) is a name a suite gives to a "
          "type with parameters, and is what --planners and reports "
          "use. A scenario run alone runs every type under its own "
          "name.",
      .options = {
          PluginOption(),
          PythonOption(),
          {.name = "suite",
           .repeatable = true,
           .value_name = "S.json",
           .default_text = "scenarios/suites/paper.json",
           .help = "list the variants of this suite"},
          {.name = "json", .takes_value = false, .help = "the types as JSON"},
      }};
  return spec;
}

namespace {

nlohmann::json TypeJson(const PlannerInfo& info) {
  nlohmann::json params = nlohmann::json::array();
  for (const ParamSpec& p : info.params) {
    params.push_back({{"name", p.name},
                      {"default", p.DefaultText()},
                      {"range", p.RangeText()},
                      {"doc", p.doc}});
  }
  return {{"type", info.type},
          {"origin", info.origin},
          {"description", info.description},
          {"params", params}};
}

void PrintType(const PlannerInfo& info) {
  std::cout << info.type << "  (" << info.origin << ")\n  " << info.description
            << "\n";
  for (const ParamSpec& p : info.params) {
    std::cout << "    " << p.name << " = " << p.DefaultText() << "  "
              << p.RangeText() << "\n        " << p.doc << "\n";
  }
  std::cout << "\n";
}

// The variants of the suites of --suite.
std::vector<PlannerVariant> SuiteVariants(const CliArgs& args,
                                          const PlannerRegistry& registry) {
  std::vector<PlannerVariant> variants;
  for (const std::string& file : SuiteFiles(args)) {
    for (PlannerVariant& v : LoadSuiteOrScenario(file, registry).planners) {
      variants.push_back(std::move(v));
    }
  }
  return variants;
}

// The types NAME... ask for: a type by its name, a variant by its type.
// Says which variant a name is; an unknown name fails, with the nearest.
std::vector<const PlannerInfo*> TypesNamed(const CliArgs& args,
                                           const PlannerRegistry& registry) {
  const std::vector<PlannerVariant> variants = SuiteVariants(args, registry);
  std::vector<std::string> known;
  for (const PlannerInfo& info : registry.planners()) {
    known.push_back(info.type);
  }
  for (const PlannerVariant& v : variants) {
    known.push_back(v.name);
  }
  std::vector<const PlannerInfo*> types;
  for (const std::string& name : args.positional()) {
    std::string type = name;
    for (const PlannerVariant& v : variants) {
      if (v.name == name && registry.Find(name) == nullptr) {
        type = v.type;
        if (!args.Has("json")) {
          std::cout << "variant " << v.name << ": type " << v.type
                    << (v.params.empty() ? "" : ", " + v.params.dump())
                    << "\n\n";
        }
        break;
      }
    }
    const PlannerInfo* info = registry.Find(type);
    if (info == nullptr) {
      args.Fail(name,
                "no planner type or variant of that name (`povbench "
                "planners` lists them)" +
                    DidYouMean(name, known));
    }
    types.push_back(info);
  }
  return types;
}

}  // namespace

int RunPlannersCommand(const std::vector<std::string>& argv) {
  const CliArgs args(PlannersCommandSpec(), argv);
  const PlannerRegistry registry = RegistryWithPlugins(args);
  std::vector<const PlannerInfo*> types;
  if (args.positional().empty()) {
    for (const PlannerInfo& info : registry.planners()) {
      types.push_back(&info);
    }
  } else {
    types = TypesNamed(args, registry);
  }
  if (args.Has("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const PlannerInfo* info : types) {
      out.push_back(TypeJson(*info));
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  if (args.positional().empty()) {
    std::cout << "planner types (a suite's \"type\"; their parameters with "
                 "default and range):\n\n";
  }
  for (const PlannerInfo* info : types) {
    PrintType(*info);
  }
  if (args.positional().empty()) {
    PrintVariants(args, registry);
  }
  return 0;
}

}  // namespace povbench
