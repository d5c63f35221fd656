#include <algorithm>
#include <cmath>
#include <future>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "common/random.h"
#include "report/metrics.h"
#include "report/pair_estimates.h"
#include "report/report.h"
#include "report/stats.h"

namespace povbench {

namespace {

double Mean(const std::vector<double>& v) {
  if (v.empty()) {
    return 0.0;
  }
  double s = 0.0;
  for (double x : v) {
    s += x;
  }
  return s / v.size();
}

// One metric pooled over a row's episodes, or nullopt when no episode has
// a value to pool.
std::optional<double> Pooled(const MetricDef& m,
                             const std::vector<const EpisodeResult*>& episodes,
                             const std::set<std::string>& common_pairs) {
  std::vector<double> values;
  bool any = false;
  for (const EpisodeResult* e : episodes) {
    const std::optional<double> v = MetricValue(m, *e);
    if (!v || !std::isfinite(*v)) {
      continue;  // No value, or no obstacle at all (clearance).
    }
    any = true;
    if ((m.pool == Pool::kMeanOverSuccess && !e->success()) ||
        (m.pool == Pool::kMeanOverCommon &&
         !common_pairs.count(TrialKey(*e)))) {
      continue;
    }
    values.push_back(m.pool == Pool::kCountCollided
                         ? (e->outcome == Outcome::kCollision ? 1.0 : 0.0)
                         : *v);
  }
  if (!any) {
    return std::nullopt;
  }
  if (m.pool == Pool::kCountCollided) {
    return std::accumulate(values.begin(), values.end(), 0.0);
  }
  return Mean(values);
}

void PoolCompute(const std::vector<const EpisodeResult*>& episodes,
                 SummaryRow* row) {
  TimeHistogram pooled;
  TimeHistogram pooled_cpu;
  double compute_sum = 0.0;
  int actions = 0;
  for (const EpisodeResult* e : episodes) {
    pooled.Merge(e->compute_hist);
    pooled_cpu.Merge(e->compute_cpu_hist);
    compute_sum += e->compute_ms.mean * e->compute_ms.n;
    actions += e->compute_ms.n;
    row->compute_max_ms = std::max(row->compute_max_ms, e->compute_ms.max);
  }
  row->compute_mean_ms = actions > 0 ? compute_sum / actions : 0.0;
  row->compute_p50_ms = pooled.Quantile(0.5);
  row->compute_p95_ms = pooled.Quantile(0.95);
  row->compute_cpu_p50_ms = pooled_cpu.Quantile(0.5);
  row->compute_cpu_p95_ms = pooled_cpu.Quantile(0.95);
  row->compute_samples = pooled.count();
  row->compute_cpu_samples = pooled_cpu.count();
}

// `interval` widened, if need be, to hold `estimate`.
std::pair<double, double> Containing(std::pair<double, double> interval,
                                     double estimate) {
  return {std::min(interval.first, estimate),
          std::max(interval.second, estimate)};
}

SummaryRow SummarizeRow(const std::string& scenario, const std::string& planner,
                        const std::vector<const EpisodeResult*>& episodes,
                        const std::set<std::string>& common_pairs) {
  SummaryRow row;
  row.scenario = scenario;
  row.planner = planner;
  row.n = static_cast<int>(episodes.size());
  std::map<std::string, int> outcomes;
  for (const EpisodeResult* e : episodes) {
    ++outcomes[OutcomeName(e->outcome)];
    row.successes += e->success();
    row.n_common += common_pairs.count(TrialKey(*e)) > 0;
  }
  row.success_rate =
      row.n > 0 ? static_cast<double>(row.successes) / row.n : 0.0;
  const PairEstimates est = EstimateByPair(
      episodes, common_pairs, HashString(scenario + "\x1f" + planner));
  row.pairs = est.pairs;
  row.repeats = std::max(1, est.max_trials);
  row.success_ci95 =
      row.repeats > 1 ? est.success_ci95 : WilsonInterval(row.successes, row.n);
  if (row.repeats > 1) {
    row.sensitivity = est.sensitivity;
    row.metric_ci95 = est.metric_ci95;
  }
  for (const MetricDef& m : EpisodeMetrics()) {
    if (m.pool == Pool::kNone) {
      continue;
    }
    const std::optional<double> value = Pooled(m, episodes, common_pairs);
    // Rows always carry the summaries older readers expect; metrics that
    // not every episode has (BARN score, near-miss time) only when present.
    if (value || m.column != Column::kWhenPresent) {
      row.metrics[std::string(m.summary_key)] = value.value_or(0.0);
    }
  }
  // A percentile bootstrap may, on a skewed sample, leave its estimate
  // outside; an interval shown beside an estimate must contain it.
  row.success_ci95 = Containing(row.success_ci95, row.success_rate);
  for (auto& [key, interval] : row.metric_ci95) {
    if (const auto it = row.metrics.find(key); it != row.metrics.end()) {
      interval = Containing(interval, it->second);
    }
  }
  PoolCompute(episodes, &row);
  for (const auto& [name, count] : outcomes) {
    row.outcomes.emplace_back(name, count);
  }
  return row;
}

std::vector<const EpisodeResult*> Values(
    const std::map<std::string, const EpisodeResult*>& by_trial) {
  std::vector<const EpisodeResult*> out;
  for (const auto& [key, e] : by_trial) {
    out.push_back(e);
  }
  return out;
}

// The pair-level test when pairs ran several trials.
void ComparePairs(const std::map<std::string, const EpisodeResult*>& of_a,
                  const std::map<std::string, const EpisodeResult*>& of_b,
                  Comparison* c) {
  const std::vector<const EpisodeResult*> a = Values(of_a);
  const std::vector<const EpisodeResult*> b = Values(of_b);
  c->repeats = std::max(MostTrialsPerPair(a), MostTrialsPerPair(b));
  if (c->repeats <= 1) {
    return;
  }
  const std::map<std::string, double> pa = PairSuccessProbabilities(a);
  const std::map<std::string, double> pb = PairSuccessProbabilities(b);
  std::vector<double> differences;
  for (const auto& [pair, p] : pa) {
    if (const auto it = pb.find(pair); it != pb.end()) {
      differences.push_back(p - it->second);
    }
  }
  c->tested_pairs = static_cast<int>(differences.size());
  double sum = 0.0;
  for (double d : differences) {
    sum += d;
  }
  c->pair_success_diff = differences.empty() ? 0.0 : sum / differences.size();
  const uint64_t seed = HashString(c->scenario + "\x1f" + c->a + "\x1f" + c->b);
  c->permutation_p = SignFlipPermutationP(differences, seed);
  // Path length by pair, over the pairs both completed at least once.
  const std::map<std::string, double> la = PairMeanPathOfSuccesses(a);
  const std::map<std::string, double> lb = PairMeanPathOfSuccesses(b);
  std::vector<double> paths;
  double path_sum = 0.0;
  for (const auto& [pair, l] : la) {
    if (const auto it = lb.find(pair); it != lb.end()) {
      paths.push_back(l - it->second);
      path_sum += paths.back();
    }
  }
  c->path_pairs = static_cast<int>(paths.size());
  c->pair_path_diff_m = paths.empty() ? 0.0 : path_sum / paths.size();
  c->pair_path_permutation_p = SignFlipPermutationP(paths, seed + 1);
}

Comparison Compare(const std::string& scenario, const std::string& a,
                   const std::string& b,
                   const std::map<std::string, const EpisodeResult*>& of_a,
                   const std::map<std::string, const EpisodeResult*>& of_b) {
  Comparison c;
  c.scenario = scenario;
  c.a = a;
  c.b = b;
  std::vector<double> differences;
  for (const auto& [pair, ea] : of_a) {
    const auto it = of_b.find(pair);
    if (it == of_b.end()) {
      continue;
    }
    const EpisodeResult* eb = it->second;
    ++c.n_pairs;
    if (ea->success() && eb->success()) {
      ++c.both;
      differences.push_back(ea->path_length_m - eb->path_length_m);
    } else if (ea->success()) {
      ++c.a_only;
    } else if (eb->success()) {
      ++c.b_only;
    }
  }
  c.mcnemar_p = McNemarExactP(c.a_only, c.b_only);
  c.n_common = static_cast<int>(differences.size());
  c.path_median_diff_m = Quantile(differences, 0.5);
  c.wilcoxon_p = WilcoxonSignedRank(differences).p;
  ComparePairs(of_a, of_b, &c);
  return c;
}

}  // namespace

namespace {

// A group's episodes (a scenario, or "all") by planner, then by trial key.
using ByPlanner =
    std::map<std::string, std::map<std::string, const EpisodeResult*>>;

// Episodes in order: scenario and planner in their first-seen order (as
// context.order gives it), pairs and repeats ascending.
void SortEpisodes(const std::vector<std::string>& scenarios,
                  const std::vector<std::string>& planners, Report* report) {
  auto rank = [](const std::vector<std::string>& order, const std::string& x) {
    return std::find(order.begin(), order.end(), x) - order.begin();
  };
  auto key = [&](const EpisodeResult& e) {
    return std::make_tuple(rank(scenarios, e.scenario), e.pair, e.repeat,
                           rank(planners, e.planner));
  };
  std::stable_sort(report->episodes.begin(), report->episodes.end(),
                   [&](const EpisodeResult& x, const EpisodeResult& y) {
                     return key(x) < key(y);
                   });
}

// The trials (pair and repeat) every planner present completed.
std::set<std::string> CommonSuccesses(const std::vector<std::string>& planners,
                                      const ByPlanner& per_planner) {
  std::set<std::string> common;
  bool first = true;
  for (const std::string& planner : planners) {
    const auto it = per_planner.find(planner);
    if (it == per_planner.end()) {
      continue;
    }
    std::set<std::string> done;
    for (const auto& [pair, e] : it->second) {
      if (e->success()) {
        done.insert(pair);
      }
    }
    if (first) {
      common = std::move(done);
      first = false;
    } else {
      std::set<std::string> both;
      std::set_intersection(common.begin(), common.end(), done.begin(),
                            done.end(), std::inserter(both, both.begin()));
      common = std::move(both);
    }
  }
  return common;
}

// A group's rows and comparisons.
struct GroupSummary {
  std::vector<SummaryRow> rows;
  std::vector<Comparison> comparisons;
};

GroupSummary SummarizeGroup(const std::string& group,
                            const std::vector<std::string>& planners,
                            const ByPlanner& per_planner) {
  GroupSummary out;
  const std::set<std::string> common = CommonSuccesses(planners, per_planner);
  for (const std::string& planner : planners) {
    const auto it = per_planner.find(planner);
    if (it == per_planner.end()) {
      continue;
    }
    std::vector<const EpisodeResult*> episodes;
    for (const auto& [pair, e] : it->second) {
      episodes.push_back(e);
    }
    out.rows.push_back(SummarizeRow(group, planner, episodes, common));
  }
  for (size_t i = 0; i < planners.size(); ++i) {
    for (size_t j = i + 1; j < planners.size(); ++j) {
      const auto a = per_planner.find(planners[i]);
      const auto b = per_planner.find(planners[j]);
      if (a != per_planner.end() && b != per_planner.end()) {
        out.comparisons.push_back(
            Compare(group, planners[i], planners[j], a->second, b->second));
      }
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> ReportOrder(const Report& report, const char* field,
                                     const std::string EpisodeResult::*member) {
  std::vector<std::string> order;
  std::set<std::string> seen;
  if (report.context.contains("order") &&
      report.context["order"].contains(field)) {
    for (const auto& name : report.context["order"][field]) {
      if (name.is_string() && seen.insert(name.get<std::string>()).second) {
        order.push_back(name.get<std::string>());
      }
    }
  }
  for (const EpisodeResult& e : report.episodes) {
    if (seen.insert(e.*member).second) {
      order.push_back(e.*member);
    }
  }
  return order;
}

std::vector<std::string> SummaryOrder(const Report& report,
                                      const std::string SummaryRow::*member) {
  std::vector<std::string> order;
  std::set<std::string> seen;
  for (const SummaryRow& s : report.summary) {
    if (seen.insert(s.*member).second) {
      order.push_back(s.*member);
    }
  }
  return order;
}

void Summarize(Report* report) {
  const std::vector<std::string> scenarios =
      ReportOrder(*report, "scenarios", &EpisodeResult::scenario);
  const std::vector<std::string> planners =
      ReportOrder(*report, "planners", &EpisodeResult::planner);
  SortEpisodes(scenarios, planners, report);
  std::map<std::string, ByPlanner> by;  // Scenario or "all".
  for (const EpisodeResult& e : report->episodes) {
    const std::string trial = TrialKey(e);
    by[e.scenario][e.planner][trial] = &e;
    by["all"][e.planner][trial] = &e;
  }
  std::vector<std::string> groups = scenarios;
  if (scenarios.size() > 1) {
    groups.push_back("all");
  }
  // The groups are independent (each row's bootstrap is seeded by its
  // names), and "all" is as much work as the rest together: it is
  // summarised on a thread of its own beside the others, and the results
  // are joined in the groups' order, so they are the same either way.
  std::vector<const ByPlanner*> of_group;
  for (const std::string& group : groups) {
    of_group.push_back(&by[group]);  // Before any thread reads `by`.
  }
  std::vector<GroupSummary> parts(groups.size());
  auto summarize = [&](size_t g) {
    parts[g] = SummarizeGroup(groups[g], planners, *of_group[g]);
  };
  // "all", when there is one, is the last group.
  const bool has_all = !groups.empty() && groups.back() == "all";
  const size_t scenario_groups = groups.size() - (has_all ? 1 : 0);
  std::future<void> all;  // Destroyed (so waited for) before `parts`.
  if (has_all) {
    all = std::async(std::launch::async, summarize, scenario_groups);
  }
  for (size_t g = 0; g < scenario_groups; ++g) {
    summarize(g);
  }
  if (has_all) {
    all.get();
  }
  report->summary.clear();
  report->comparisons.clear();
  for (GroupSummary& part : parts) {
    std::move(part.rows.begin(), part.rows.end(),
              std::back_inserter(report->summary));
    std::move(part.comparisons.begin(), part.comparisons.end(),
              std::back_inserter(report->comparisons));
  }
}

}  // namespace povbench
