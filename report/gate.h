#pragma once

#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/report.h"

namespace povbench {

// What a CI gate tolerates between a baseline report and a new one on the
// same suite, per (scenario, planner) row present in both (the pooled
// "all" row included). Every rule can be set in a rules file
// (`povbench gate --rules G.json`); a negative value switches it off.
struct GateRules {
  double success_drop = 0.10;   // Success rate may fall this much (absolute).
  double mcnemar_alpha = 0.05;  // A paired drop this significant fails.
  double spl_drop = 0.05;       // SPL may fall this much.
  int collisions_increase = 0;  // Collision episodes may grow by this many.
  double compute_p95_ratio = 1.5;  // p95 compute may grow by this factor,
  double compute_floor_ms = 0.25;  // measured from at least this p95.
  // "cpu": the planner call's thread CPU time, which a busy machine does not
  // inflate (the default, for CI runners); "wall": the steady clock.
  std::string compute_clock = "cpu";
  // Scale the compute limits by the ratio of the two reports'
  // context.machine_speed_ms (one fixed workload timed on the machine that
  // made each report), so that a slower CI runner is not a regression.
  bool compute_machine_scale = true;
  // Any other summarised metric (report/metrics.h) by its summary key: how
  // much it may worsen, in its own unit, in the direction the metric table
  // calls worse (`"metrics": {"near_miss_s": 0.5}` in a rules file).
  std::map<std::string, double> metric_limits;
};

class JsonNode;

// One key of a rules file. The table of them (GateRuleKeys) is the one
// list: the reader, `povbench help gate` and the test that holds
// docs/schemas/gate-rules.schema.json to it all use it.
struct GateRuleKey {
  std::string_view key;
  // Its value in `rules`, as JSON: of GateRules{}, the default.
  nlohmann::json (*value)(const GateRules& rules);
  // Sets it from `node`; throws InputError naming the key.
  void (*read)(const JsonNode& node, GateRules* rules);
  std::string_view takes;  // What it takes, for help, beyond its default.
};
std::span<const GateRuleKey> GateRuleKeys();

// Throws InputError naming the file and key (unknown keys included).
GateRules ReadGateRules(const std::string& file);

struct GateCheck {
  std::string scenario;
  std::string planner;
  std::string rule;
  std::string baseline;  // The values as printed.
  std::string current;
  std::string limit;
  bool passed = true;
};

struct GateResult {
  std::vector<GateCheck> checks;
  bool passed = true;
  int compared_rows = 0;
  // The factor the compute limits were multiplied by (1 when either report
  // has no machine speed or the rule is off), and the two speeds in ms.
  double machine_scale = 1.0;
  double baseline_speed_ms = 0.0;
  double current_speed_ms = 0.0;
};

// Compares the rows both reports have, and fails a row of the baseline
// that the report lacks or covers with fewer pairs or trials a pair;
// throws InputError (naming `report_file`) when they share no row, i.e.
// are not of the same suite.
GateResult Gate(const Report& baseline, const Report& current,
                const GateRules& rules, const std::string& report_file);

// A Markdown table of every check, failures first, and a verdict line.
std::string FormatGate(const GateResult& result);

}  // namespace povbench
