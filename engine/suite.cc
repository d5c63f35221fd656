#include "engine/suite.h"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "common/input_error.h"
#include "common/json_node.h"
#include "world/scenario/scenario.h"
#include "world/sensors/sensor_specs.h"

namespace povbench {

namespace {

std::string FormatValue(const nlohmann::json& v) {
  if (v.is_number_float()) {
    std::ostringstream out;
    out << v.get<double>();
    return out.str();
  }
  return v.is_string() ? v.get<std::string>() : v.dump();
}

PlannerVariant MakeVariant(std::string name, const std::string& type,
                           nlohmann::json params,
                           const PlannerRegistry& registry,
                           const std::string& file, const std::string& path) {
  PlannerVariant v;
  v.name = std::move(name);
  v.type = type;
  v.info = &registry.Get(type, file, path + ".type");
  v.params = params.is_null() ? nlohmann::json::object() : std::move(params);
  v.values = ResolveParams(v.info->params, v.params, file, path + ".params");
  return v;
}

nlohmann::json LoadScenarioDocument(const std::string& path,
                                    const nlohmann::json& overrides,
                                    const std::string& suite_file,
                                    const std::string& place) {
  std::error_code error;
  if (!std::filesystem::exists(path, error) && !error) {
    throw InputError(suite_file, place, "scenario file not found: " + path);
  }  // Other errors (a symlink loop) are the reader's, naming the file.
  nlohmann::json doc = ApplyOverrides(ParseJsonFile(path), overrides);
  // Validate now, so a bad scenario fails before any episode runs.
  ParseScenario(doc, path);
  return doc;
}

}  // namespace

std::vector<std::pair<std::string, nlohmann::json>> ExpandSweep(
    const std::string& name, const nlohmann::json& params,
    const nlohmann::json& sweep, const std::string& file,
    const std::string& path) {
  const JsonNode node(sweep, file, path);
  node.ExpectObject();
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> axes;
  for (auto it = sweep.begin(); it != sweep.end(); ++it) {
    const JsonNode values = node.At(it.key());
    if (values.ArraySize() == 0) {
      values.Fail("a sweep needs at least one value");
    }
    axes.emplace_back(it.key(), std::vector<nlohmann::json>(it.value().begin(),
                                                            it.value().end()));
  }
  std::vector<std::pair<std::string, nlohmann::json>> out;
  std::vector<size_t> index(axes.size(), 0);
  while (true) {
    nlohmann::json p = params.is_null() ? nlohmann::json::object() : params;
    std::string label;
    for (size_t a = 0; a < axes.size(); ++a) {
      const nlohmann::json& value = axes[a].second[index[a]];
      p[axes[a].first] = value;
      label +=
          (label.empty() ? "" : ",") + axes[a].first + "=" + FormatValue(value);
    }
    out.emplace_back(axes.empty() ? name : name + "[" + label + "]",
                     std::move(p));
    // Odometer increment, last axis fastest.
    size_t a = axes.size();
    while (a > 0) {
      --a;
      if (++index[a] < axes[a].second.size()) {
        break;
      }
      index[a] = 0;
      if (a == 0) {
        return out;
      }
    }
    if (axes.empty()) {
      return out;
    }
  }
}

Suite LoadSuiteOrScenario(const std::string& file,
                          const PlannerRegistry& registry) {
  return ParseSuiteOrScenario(ParseJsonFile(file), file, registry);
}

namespace {

// A bare scenario: every registered planner's default variants (but the
// named readings, VariantSpec::in_bare_runs).
Suite BareScenarioSuite(const nlohmann::json& doc, const std::string& file,
                        const PlannerRegistry& registry, Suite suite) {
  ParseScenario(doc, file);
  suite.name = JsonNode(doc, file, "").StringOr("name", file);
  suite.scenarios.push_back({file, doc});
  for (const PlannerInfo& info : registry.planners()) {
    for (const VariantSpec& variant : info.DefaultVariants()) {
      if (!variant.in_bare_runs) {
        continue;
      }
      suite.planners.push_back(MakeVariant(
          variant.name, info.type, variant.params, registry, file, "planners"));
    }
  }
  return suite;
}

// `"limits": {"call_s": 30, "episode_s": 3600, "worker_memory_mb": 0}`.
WallLimits ParseLimits(const JsonNode& node) {
  node.ExpectOnlyKeys({"call_s", "episode_s", "worker_memory_mb"});
  WallLimits limits;
  limits.call_s = node.NumberOr("call_s", limits.call_s);
  limits.episode_s = node.NumberOr("episode_s", limits.episode_s);
  limits.worker_memory_mb =
      node.NumberOr("worker_memory_mb", limits.worker_memory_mb);
  if (limits.call_s <= 0.0) {
    node.At("call_s").Fail("must be > 0");
  }
  if (limits.episode_s <= 0.0) {
    node.At("episode_s").Fail("must be > 0");
  }
  if (limits.worker_memory_mb < 0.0) {
    node.At("worker_memory_mb").Fail("must be >= 0 (0: no limit)");
  }
  return limits;
}

void ReadRunOptions(const JsonNode& root, Suite* suite) {
  if (root.Has("overrides")) {
    root.At("overrides").ExpectObject();
    suite->overrides = root.raw()["overrides"];
  }
  if (root.Has("repeats")) {
    // Every scenario's trials per pair, as an override of its episodes
    // (the scenario validates the value).
    const JsonNode repeats = root.At("repeats");
    repeats.Int();
    suite->overrides["episodes"]["repeats"] = repeats.raw();
  }
  if (root.Has("perturbation")) {
    suite->perturbation = ParsePerturbation(root.At("perturbation"));
  }
  if (root.Has("seed")) {
    const int seed = root.At("seed").Int();
    if (seed < 0) {
      root.At("seed").Fail("must be >= 0");
    }
    suite->seed = static_cast<uint64_t>(seed);
  }
  if (root.Has("limits")) {
    suite->limits = ParseLimits(root.At("limits"));
  }
  suite->record_trajectories = root.BoolOr("record_trajectories", false);
  if (root.Has("segmentation")) {
    suite->segmentation = ParseSegmentation(root.At("segmentation"));
  }
  if (root.Has("odometry")) {
    suite->odometry = ParseOdometry(root.At("odometry"));
  }
}

void ReadScenarios(const JsonNode& scenarios, const std::string& file,
                   Suite* suite) {
  if (scenarios.ArraySize() == 0) {
    scenarios.Fail("a suite needs at least one scenario");
  }
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  std::set<std::string> names;
  for (const JsonNode& s : scenarios.Elements()) {
    const std::string path = (base / s.String()).lexically_normal().string();
    nlohmann::json scenario_doc =
        LoadScenarioDocument(path, suite->overrides, file, s.path());
    const std::string name = scenario_doc.value("name", path);
    if (!names.insert(name).second) {
      s.Fail("two scenarios are named \"" + name + "\"");
    }
    suite->scenarios.push_back({path, std::move(scenario_doc)});
  }
}

// A planner entry's parameters: those of the type's declared variant of
// the same name (so that {"name": "povnav+", "type": "povnav"} is the
// planner's own povnav+), with the entry's own params on top.
nlohmann::json EntryParams(const JsonNode& p, const PlannerInfo& info,
                           const std::string& name) {
  nlohmann::json params = nlohmann::json::object();
  for (const VariantSpec& v : info.DefaultVariants()) {
    if (v.name == name) {
      params = v.params;
    }
  }
  if (p.Has("params")) {
    p.At("params").ExpectObject();
    params.merge_patch(p.raw()["params"]);
  }
  return params;
}

// Checks each swept value on its own first, so that an unknown name or a
// bad value is reported where it is written (planners[i].sweep.w1), not at
// the variant's params, where it does not appear.
void CheckSweepValues(const JsonNode& p, const PlannerInfo& info,
                      const std::string& file) {
  const nlohmann::json& sweep = p.raw()["sweep"];
  for (auto it = sweep.begin(); it != sweep.end(); ++it) {
    for (const nlohmann::json& value : it.value()) {
      nlohmann::json one = nlohmann::json::object();
      one[it.key()] = value;
      ResolveParams(info.params, one, file, p.path() + ".sweep");
    }
  }
}

// The planner type of an entry: "type", or "python": "module:Class", a
// Python planner class the caller has registered (origin python:module:Class:
// the CLI's --python and the Python module do, for every such entry).
const PlannerInfo& EntryPlanner(const JsonNode& p, const std::string& file,
                                const PlannerRegistry& registry) {
  if (p.Has("type") == p.Has("python")) {
    p.Fail("a planner entry needs \"type\" or \"python\" (one of them)");
  }
  if (p.Has("type")) {
    return registry.Get(p.At("type").String(), file, p.path() + ".type");
  }
  const std::string spec = p.At("python").String();
  for (const PlannerInfo& info : registry.planners()) {
    if (info.origin == "python:" + spec) {
      return info;
    }
  }
  p.At("python").Fail("the Python planner \"" + spec +
                      "\" is not loaded (expected module:Class)");
}

void ReadPlanners(const JsonNode& planners, const std::string& file,
                  const PlannerRegistry& registry, Suite* suite) {
  if (planners.ArraySize() == 0) {
    planners.Fail("a suite needs at least one planner");
  }
  std::set<std::string> variant_names;
  for (const JsonNode& p : planners.Elements()) {
    p.ExpectOnlyKeys({"name", "type", "python", "params", "sweep"});
    const PlannerInfo& info = EntryPlanner(p, file, registry);
    const std::string type = info.type;
    const std::string name = p.StringOr("name", info.DefaultVariantName());
    const nlohmann::json params = EntryParams(p, info, name);
    std::vector<std::pair<std::string, nlohmann::json>> variants = {
        {name, params}};
    if (p.Has("sweep")) {
      variants = ExpandSweep(name, params, p.raw()["sweep"], file,
                             p.path() + ".sweep");
      CheckSweepValues(p, info, file);
    }
    for (auto& [variant_name, variant_params] : variants) {
      if (!variant_names.insert(variant_name).second) {
        p.Fail("two planner variants are named \"" + variant_name + "\"");
      }
      suite->planners.push_back(MakeVariant(variant_name, type, variant_params,
                                            registry, file, p.path()));
    }
  }
}

}  // namespace

Suite ParseSuiteOrScenario(const nlohmann::json& doc, const std::string& file,
                           const PlannerRegistry& registry) {
  const JsonNode root(doc, file, "");
  root.ExpectObject();
  const std::string schema = root.StringOr("schema", "");
  Suite suite;
  suite.file = file;
  suite.source = doc;
  if (schema == kScenarioSchema) {
    return BareScenarioSuite(doc, file, registry, std::move(suite));
  }
  if (schema != kSuiteSchema) {
    root.At("schema").Fail("expected \"" + std::string(kSuiteSchema) +
                           "\" or \"" + kScenarioSchema + "\", found \"" +
                           schema + "\"");
  }
  root.ExpectOnlyKeys({"schema", "name", "description", "scenarios", "planners",
                       "segmentation", "odometry", "overrides", "seed",
                       "record_trajectories", "repeats", "perturbation",
                       "limits"});
  suite.name = root.At("name").String();
  suite.description = root.StringOr("description", "");
  ReadRunOptions(root, &suite);
  ReadScenarios(root.At("scenarios"), file, &suite);
  ReadPlanners(root.At("planners"), file, registry, &suite);
  return suite;
}

Suite CombineSuites(std::vector<Suite> suites) {
  Suite out = std::move(suites.front());
  for (size_t i = 1; i < suites.size(); ++i) {
    Suite& s = suites[i];
    for (SuiteScenario& sc : s.scenarios) {
      bool known = false;
      for (const SuiteScenario& mine : out.scenarios) {
        known = known || mine.document.value("name", "") ==
                             sc.document.value("name", "");
      }
      if (!known) {
        out.scenarios.push_back(std::move(sc));
      }
    }
    for (PlannerVariant& v : s.planners) {
      bool known = false;
      for (const PlannerVariant& mine : out.planners) {
        if (mine.name == v.name) {
          known = true;
          if (mine.type != v.type || mine.params != v.params) {
            throw InputError(s.file, "planners",
                             "variant \"" + v.name +
                                 "\" differs from the one in " + out.file);
          }
        }
      }
      if (!known) {
        out.planners.push_back(std::move(v));
      }
    }
    out.name += "+" + s.name;
  }
  return out;
}

}  // namespace povbench
