#include "report/gate.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "common/fixed_text.h"
#include "common/input_error.h"
#include "common/json_node.h"
#include "common/random.h"
#include "report/metrics.h"
#include "report/pair_estimates.h"
#include "report/stats.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

void Read(const JsonNode& node, double* x) {
  *x = node.Number();
}
void Read(const JsonNode& node, int* x) {
  *x = node.Int();
}
void Read(const JsonNode& node, bool* x) {
  *x = node.Bool();
}

// A key that is one member of GateRules, read as its type.
template <auto kMember>
constexpr GateRuleKey MemberKey(std::string_view key,
                                std::string_view takes = "") {
  return {
      key, [](const GateRules& r) { return nlohmann::json(r.*kMember); },
      [](const JsonNode& node, GateRules* r) { Read(node, &(r->*kMember)); },
      takes};
}

void ReadClock(const JsonNode& node, GateRules* r) {
  r->compute_clock = node.String();
  if (r->compute_clock != "cpu" && r->compute_clock != "wall") {
    node.Fail("expected \"cpu\" or \"wall\"");
  }
}

void ReadMetricLimits(const JsonNode& metrics, GateRules* r) {
  metrics.ExpectObject();
  for (const auto& [key, value] : metrics.raw().items()) {
    const MetricDef* m = FindMetric(key);
    if (m == nullptr || m->summary_key != key || m->better == Better::kNone) {
      metrics.At(key).Fail("not a summary metric with a better direction");
    }
    r->metric_limits[key] = metrics.At(key).Number();
  }
}

// In the order of docs/formats.md and the schema.
const GateRuleKey kRuleKeys[] = {
    MemberKey<&GateRules::success_drop>("success_drop"),
    MemberKey<&GateRules::mcnemar_alpha>("mcnemar_alpha"),
    MemberKey<&GateRules::spl_drop>("spl_drop"),
    MemberKey<&GateRules::collisions_increase>("collisions_increase"),
    MemberKey<&GateRules::compute_p95_ratio>("compute_p95_ratio"),
    MemberKey<&GateRules::compute_floor_ms>("compute_floor_ms"),
    {"compute_clock",
     [](const GateRules& r) { return nlohmann::json(r.compute_clock); },
     ReadClock, "\"cpu\" or \"wall\""},
    MemberKey<&GateRules::compute_machine_scale>("compute_machine_scale"),
    {"metrics",
     [](const GateRules& r) { return nlohmann::json(r.metric_limits); },
     ReadMetricLimits, "a limit per summary metric: {\"near_miss_s\": 0.5}"},
};

}  // namespace

std::span<const GateRuleKey> GateRuleKeys() {
  return kRuleKeys;
}

GateRules ReadGateRules(const std::string& file) {
  const nlohmann::json doc = ParseJsonFile(file);
  const JsonNode root(doc, file, "");
  std::vector<std::string_view> keys;
  for (const GateRuleKey& k : kRuleKeys) {
    keys.push_back(k.key);
  }
  root.ExpectOnlyKeys(keys);
  GateRules rules;
  for (const GateRuleKey& k : kRuleKeys) {
    if (root.Has(k.key)) {
      k.read(root.At(k.key), &rules);
    }
  }
  return rules;
}

namespace {

// A metric may worsen by at most `limit` (in the direction the metric table
// calls worse); a negative limit switches the check off.
GateCheck CheckMetric(const MetricDef& m, const std::string& rule, double limit,
                      const SummaryRow& was, const SummaryRow& now) {
  const bool higher = m.better == Better::kHigher;
  const double before = was.Metric(m.summary_key);
  const double after = now.Metric(m.summary_key);
  const double bound = higher ? before - limit : before + limit;
  auto text = [&](double x) {
    return m.decimals == 0 ? std::to_string(std::lround(x)) : Fixed(x, 3);
  };
  const bool ok = higher ? after >= bound - 1e-12 : after <= bound + 1e-12;
  return {now.scenario,
          now.planner,
          rule,
          text(before),
          text(after),
          (higher ? ">= " : "<= ") + text(bound),
          ok};
}

// A per-episode value for a pair-level test: success (metric null), or the
// metric as its row pools it (collided or not for counts; successes only
// for means over successes or common pairs).
std::optional<double> EpisodeValue(const MetricDef* m, const EpisodeResult& e) {
  if (m == nullptr) {
    return e.success() ? 1.0 : 0.0;
  }
  if (m->pool == Pool::kCountCollided) {
    return e.outcome == Outcome::kCollision ? 1.0 : 0.0;
  }
  if ((m->pool == Pool::kMeanOverSuccess || m->pool == Pool::kMeanOverCommon) &&
      !e.success()) {
    return std::nullopt;
  }
  const std::optional<double> v = MetricValue(*m, e);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

// Per pair, the mean of a planner's values in one scenario (or all).
std::map<std::string, double> PairMeans(const Report& report,
                                        const std::string& scenario,
                                        const std::string& planner,
                                        const MetricDef* m) {
  std::map<std::string, std::pair<double, int>> sums;
  for (const EpisodeResult& e : report.episodes) {
    if (e.planner != planner || (scenario != "all" && e.scenario != scenario)) {
      continue;
    }
    if (const std::optional<double> v = EpisodeValue(m, e)) {
      sums[PairKey(e)].first += *v;
      ++sums[PairKey(e)].second;
    }
  }
  std::map<std::string, double> out;
  for (const auto& [key, s] : sums) {
    out[key] = s.first / s.second;
  }
  return out;
}

// With repeats, whether a row's change is beyond noise: the one-sided paired
// sign-flip test on per-pair means (current - baseline, signed so that
// worse is negative) over the pairs both have, for the alternative that
// the row got worse (a gate looks for regressions only); `worse` when
// their mean moved that way.
struct PairChange {
  double p = 1.0;
  bool worse = false;
};
PairChange PairLevelChange(const Report& baseline, const Report& current,
                           const SummaryRow& row, const MetricDef* m) {
  const auto was = PairMeans(baseline, row.scenario, row.planner, m);
  const auto now = PairMeans(current, row.scenario, row.planner, m);
  const double sign = m == nullptr || m->better == Better::kHigher ? 1.0 : -1.0;
  std::vector<double> differences;
  double sum = 0.0;
  for (const auto& [key, value] : now) {
    if (const auto it = was.find(key); it != was.end()) {
      differences.push_back(sign * (value - it->second));
      sum += differences.back();
    }
  }
  PairChange c;
  c.worse = sum < 0.0;
  c.p = SignFlipPermutationP(
      differences,
      HashString(row.scenario + "\x1f" + row.planner + "\x1f" +
                 (m ? std::string(m->key) : "success")),
      10000, Tail::kBelow);
  return c;
}

// Paired success counts of a planner in one scenario (or all) between the
// two reports: pairs only the baseline completed, and only the current.
std::pair<int, int> PairedChange(const Report& baseline, const Report& current,
                                 const std::string& scenario,
                                 const std::string& planner) {
  std::map<std::string, bool> before;
  for (const EpisodeResult& e : baseline.episodes) {
    if (e.planner == planner && (scenario == "all" || e.scenario == scenario)) {
      before[PairKey(e)] = e.success();
    }
  }
  int lost = 0, gained = 0;
  for (const EpisodeResult& e : current.episodes) {
    if (e.planner != planner || (scenario != "all" && e.scenario != scenario)) {
      continue;
    }
    const auto it = before.find(PairKey(e));
    if (it == before.end()) {
      continue;
    }
    lost += it->second && !e.success();
    gained += !it->second && e.success();
  }
  return {lost, gained};
}

}  // namespace

namespace {

// context.machine_speed_ms, or 0 for a report made before it was measured.
double MachineSpeedMs(const Report& report) {
  const auto it = report.context.find("machine_speed_ms");
  return it != report.context.end() && it->is_number() ? it->get<double>()
                                                       : 0.0;
}

// The metric checks that apply to a row: SPL, collisions and the rules
// file's `metrics`, each switched on and present in both rows.
struct MetricLimit {
  const MetricDef* metric;
  std::string rule;
  double limit;
};
std::vector<MetricLimit> MetricLimits(const GateRules& rules,
                                      const SummaryRow& was,
                                      const SummaryRow& now) {
  std::vector<std::pair<std::string, double>> limits = {
      {"spl", rules.spl_drop}, {"collisions", rules.collisions_increase}};
  limits.insert(limits.end(), rules.metric_limits.begin(),
                rules.metric_limits.end());
  std::vector<MetricLimit> out;
  for (const auto& [key, limit] : limits) {
    const MetricDef* m = FindMetric(key);
    if (limit >= 0.0 && m != nullptr && was.HasMetric(key) &&
        now.HasMetric(key)) {
      // The two rules older rules files name keep their names.
      out.push_back(
          {m, key == "spl" ? "SPL" : (key == "collisions" ? "collisions" : key),
           limit});
    }
  }
  return out;
}

// Compute p95 against the baseline's, with the machines' speed ratio.
GateCheck CheckCompute(const SummaryRow& was, const SummaryRow& now,
                       const GateRules& rules, double machine_scale) {
  // A report from before CPU times were kept has none: use wall time.
  const bool cpu = rules.compute_clock == "cpu" &&
                   was.compute_cpu_p95_ms > 0.0 && now.compute_cpu_p95_ms > 0.0;
  const double before = cpu ? was.compute_cpu_p95_ms : was.compute_p95_ms;
  const double after = cpu ? now.compute_cpu_p95_ms : now.compute_p95_ms;
  const double ceiling = machine_scale * rules.compute_p95_ratio *
                         std::max(before, rules.compute_floor_ms);
  return {now.scenario,
          now.planner,
          cpu ? "compute p95 ms (cpu)" : "compute p95 ms",
          Fixed(before, 3),
          Fixed(after, 3),
          "<= " + Fixed(ceiling, 3),
          after <= ceiling};
}

// With repeats, a row's trials are K draws of each pair: a change fails
// only when it is beyond its limit and significant on the pairs (the paired
// sign-flip test at mcnemar_alpha), so that another perturbation seed of
// the same code does not fail.
std::vector<GateCheck> CheckRowOfRepeats(
    const Report& baseline, const Report& current, const SummaryRow& was,
    const SummaryRow& now, const GateRules& rules, double machine_scale) {
  std::vector<GateCheck> checks;
  const double alpha = std::max(rules.mcnemar_alpha, 0.0);
  auto pair_level = [&](GateCheck c, const MetricDef* m) {
    const PairChange change = PairLevelChange(baseline, current, now, m);
    c.rule += " (pairs)";
    c.current += ", pairs p = " + Fixed(change.p, 3);
    c.limit += ", or not p < " + Fixed(alpha, 3);
    c.passed = c.passed || !(change.worse && change.p < alpha);
    checks.push_back(std::move(c));
  };
  if (rules.success_drop >= 0.0) {
    const double floor = was.success_rate - rules.success_drop;
    pair_level({now.scenario, now.planner, "success rate",
                Fixed(was.success_rate, 3), Fixed(now.success_rate, 3),
                ">= " + Fixed(floor, 3), now.success_rate >= floor - 1e-12},
               nullptr);
  }
  for (const MetricLimit& l : MetricLimits(rules, was, now)) {
    pair_level(CheckMetric(*l.metric, l.rule, l.limit, was, now), l.metric);
  }
  if (rules.compute_p95_ratio >= 0.0) {
    checks.push_back(CheckCompute(was, now, rules, machine_scale));
  }
  return checks;
}

// The checks of one (scenario, planner) row present in both reports, in
// the order they print: success rate, paired drop, metrics, compute.
std::vector<GateCheck> CheckRow(const Report& baseline, const Report& current,
                                const SummaryRow& was, const SummaryRow& now,
                                const GateRules& rules, double machine_scale) {
  std::vector<GateCheck> checks;
  auto check = [&](const std::string& rule, std::string b, std::string c,
                   std::string limit, bool ok) {
    checks.push_back({now.scenario, now.planner, rule, std::move(b),
                      std::move(c), std::move(limit), ok});
  };
  if (was.repeats > 1 || now.repeats > 1) {
    return CheckRowOfRepeats(baseline, current, was, now, rules, machine_scale);
  }
  if (rules.success_drop >= 0.0) {
    const double floor = was.success_rate - rules.success_drop;
    check("success rate", Fixed(was.success_rate, 3),
          Fixed(now.success_rate, 3), ">= " + Fixed(floor, 3),
          now.success_rate >= floor - 1e-12);
  }
  if (rules.mcnemar_alpha >= 0.0) {
    const auto [lost, gained] =
        PairedChange(baseline, current, now.scenario, now.planner);
    const double p = McNemarExactP(lost, gained);
    const bool significant_drop = lost > gained && p < rules.mcnemar_alpha;
    check("paired drop (McNemar)", "-",
          std::to_string(lost) + " lost / " + std::to_string(gained) +
              " gained, p = " + Fixed(p, 3),
          "not p < " + Fixed(rules.mcnemar_alpha, 3), !significant_drop);
  }
  for (const MetricLimit& l : MetricLimits(rules, was, now)) {
    checks.push_back(CheckMetric(*l.metric, l.rule, l.limit, was, now));
  }
  if (rules.compute_p95_ratio >= 0.0) {
    checks.push_back(CheckCompute(was, now, rules, machine_scale));
  }
  return checks;
}

// A gate compares like with like only if the report covers the baseline:
// a row of the baseline with fewer pairs, or fewer trials a pair, would
// pass on less evidence (or on none, if the row is missing).
GateCheck CheckCoverage(const SummaryRow& was, const SummaryRow* now) {
  const auto text = [](const SummaryRow& r) {
    return std::to_string(r.pairs) + " pairs x " + std::to_string(r.repeats);
  };
  GateCheck c{was.scenario, was.planner, "pairs x trials covered",
              text(was),    "",          "at least the baseline's"};
  if (now == nullptr) {
    c.current = "row missing";
    c.passed = false;
  } else {
    c.current = text(*now);
    c.passed = now->pairs >= was.pairs && now->repeats >= was.repeats;
  }
  return c;
}

}  // namespace

GateResult Gate(const Report& baseline, const Report& current,
                const GateRules& rules, const std::string& report_file) {
  std::map<std::pair<std::string, std::string>, const SummaryRow*> base;
  for (const SummaryRow& r : baseline.summary) {
    base[{r.scenario, r.planner}] = &r;
  }
  GateResult result;
  result.baseline_speed_ms = MachineSpeedMs(baseline);
  result.current_speed_ms = MachineSpeedMs(current);
  if (rules.compute_machine_scale && result.baseline_speed_ms > 0.0 &&
      result.current_speed_ms > 0.0) {
    result.machine_scale = result.current_speed_ms / result.baseline_speed_ms;
  }
  std::map<std::pair<std::string, std::string>, const SummaryRow*> seen;
  for (const SummaryRow& now : current.summary) {
    const auto it = base.find({now.scenario, now.planner});
    if (it == base.end()) {
      continue;
    }
    seen[it->first] = &now;
    ++result.compared_rows;
    for (GateCheck& c : CheckRow(baseline, current, *it->second, now, rules,
                                 result.machine_scale)) {
      result.checks.push_back(std::move(c));
    }
  }
  for (const SummaryRow& was : baseline.summary) {
    const auto it = seen.find({was.scenario, was.planner});
    result.checks.push_back(
        CheckCoverage(was, it == seen.end() ? nullptr : it->second));
  }
  for (const GateCheck& c : result.checks) {
    result.passed = result.passed && c.passed;
  }
  if (result.compared_rows == 0) {
    throw InputError(report_file, "summary",
                     "no (scenario, planner) row in common with the baseline: "
                     "gate reports of the same suite");
  }
  return result;
}

std::string FormatGate(const GateResult& result) {
  std::ostringstream speed;
  if (result.baseline_speed_ms > 0.0 && result.current_speed_ms > 0.0) {
    speed << "machine speed (fixed workload, ms): baseline "
          << Fixed(result.baseline_speed_ms, 3) << ", now "
          << Fixed(result.current_speed_ms, 3) << "; compute limits scaled by "
          << Fixed(result.machine_scale, 3) << "\n\n";
  }
  std::vector<GateCheck> checks = result.checks;
  std::stable_sort(checks.begin(), checks.end(),
                   [](const GateCheck& a, const GateCheck& b) {
                     return !a.passed && b.passed;
                   });
  TableModel table;
  table.columns = {{"Result", false}, {"Scenario", false}, {"Planner", false},
                   {"Rule", false},   {"Baseline", true},  {"Now", true},
                   {"Limit", false}};
  int failed = 0;
  for (const GateCheck& c : checks) {
    failed += !c.passed;
    table.rows.push_back({{c.passed ? "pass" : "FAIL", !c.passed},
                          {c.scenario},
                          {c.planner},
                          {c.rule},
                          {c.baseline},
                          {c.current},
                          {c.limit}});
  }
  std::ostringstream out;
  out << speed.str() << WriteMarkdownTable(table);
  out << "\n"
      << (result.passed ? "gate passed: " : "gate FAILED: ") << failed << " of "
      << checks.size() << " checks failed over " << result.compared_rows
      << " (scenario, planner) rows\n";
  return out.str();
}

}  // namespace povbench
