#include "report/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "common/input_error.h"
#include "common/json_node.h"
#include "report/stats.h"
#include <unistd.h>

namespace povbench {

std::string EpisodeKey(const std::string& scenario, int pair,
                       const std::string& planner) {
  return scenario + "\x1f" + std::to_string(pair) + "\x1f" + planner;
}

std::string EpisodeKey(const EpisodeResult& e) {
  return EpisodeKey(e.scenario, e.pair, e.planner);
}

std::string PairKey(const std::string& scenario, int pair) {
  return scenario + "\x1f" + std::to_string(pair);
}

std::string PairKey(const EpisodeResult& e) {
  return PairKey(e.scenario, e.pair);
}

void ExpectSameRun(const Report& report, const std::string& fingerprint,
                   const std::string& file, const std::string& advice) {
  const std::string theirs = report.context.value("run_fingerprint", "");
  if (theirs != fingerprint) {
    throw InputError(file, "context.run_fingerprint",
                     "made by another suite or other options (fingerprint " +
                         theirs + ", expected " + fingerprint + "); " + advice);
  }
}

namespace {

// First-seen order of names, seeded from context.order when present.
std::vector<std::string> Order(const Report& report, const char* field,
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

SummaryRow Summarize(const std::string& scenario, const std::string& planner,
                     const std::vector<const EpisodeResult*>& episodes,
                     const std::set<std::string>& common_pairs) {
  SummaryRow row;
  row.scenario = scenario;
  row.planner = planner;
  row.n = static_cast<int>(episodes.size());
  std::map<std::string, int> outcomes;
  std::vector<double> spl, path_common, optimal_common, time_success,
      nonnavigable, clearance, jerk, barn_score;
  TimeHistogram pooled;
  TimeHistogram pooled_cpu;
  double compute_sum = 0.0;
  int actions = 0;
  for (const EpisodeResult* e : episodes) {
    ++outcomes[OutcomeName(e->outcome)];
    row.successes += e->success();
    row.collisions += e->outcome == Outcome::kCollision;
    spl.push_back(e->spl);
    if (const auto it = e->extra.find("barn_score");
        it != e->extra.end() && it->is_number()) {
      barn_score.push_back(it->get<double>());
    }
    nonnavigable.push_back(e->nonnavigable_m);
    jerk.push_back(e->jerk_rms);
    if (std::isfinite(e->min_clearance_m)) {
      clearance.push_back(e->min_clearance_m);
    }
    if (e->success()) {
      time_success.push_back(e->time_s);
    }
    if (common_pairs.count(PairKey(*e))) {
      path_common.push_back(e->path_length_m);
      optimal_common.push_back(e->optimal_length_m);
    }
    pooled.Merge(e->compute_hist);
    pooled_cpu.Merge(e->compute_cpu_hist);
    compute_sum += e->compute_ms.mean * e->compute_ms.n;
    actions += e->compute_ms.n;
    row.compute_max_ms = std::max(row.compute_max_ms, e->compute_ms.max);
  }
  row.success_rate =
      row.n > 0 ? static_cast<double>(row.successes) / row.n : 0.0;
  row.success_ci95 = WilsonInterval(row.successes, row.n);
  row.spl = Mean(spl);
  if (!barn_score.empty()) {
    row.barn_score = Mean(barn_score);
  }
  row.n_common = static_cast<int>(path_common.size());
  row.path_length_common_m = Mean(path_common);
  row.optimal_length_common_m = Mean(optimal_common);
  row.time_to_goal_s = Mean(time_success);
  row.nonnavigable_m = Mean(nonnavigable);
  row.min_clearance_m = Mean(clearance);
  row.jerk_rms = Mean(jerk);
  row.compute_mean_ms = actions > 0 ? compute_sum / actions : 0.0;
  row.compute_p50_ms = pooled.Quantile(0.5);
  row.compute_p95_ms = pooled.Quantile(0.95);
  row.compute_cpu_p50_ms = pooled_cpu.Quantile(0.5);
  row.compute_cpu_p95_ms = pooled_cpu.Quantile(0.95);
  for (const auto& [name, count] : outcomes) {
    row.outcomes.emplace_back(name, count);
  }
  return row;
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
  return c;
}

}  // namespace

void Summarize(Report* report) {
  const std::vector<std::string> scenarios =
      Order(*report, "scenarios", &EpisodeResult::scenario);
  const std::vector<std::string> planners =
      Order(*report, "planners", &EpisodeResult::planner);
  auto rank = [](const std::vector<std::string>& order, const std::string& x) {
    return std::find(order.begin(), order.end(), x) - order.begin();
  };
  std::stable_sort(
      report->episodes.begin(), report->episodes.end(),
      [&](const EpisodeResult& x, const EpisodeResult& y) {
        const auto kx = std::make_tuple(rank(scenarios, x.scenario), x.pair,
                                        rank(planners, x.planner));
        const auto ky = std::make_tuple(rank(scenarios, y.scenario), y.pair,
                                        rank(planners, y.planner));
        return kx < ky;
      });
  // Episodes by (scenario or "all") -> planner -> pair key.
  std::map<std::string,
           std::map<std::string, std::map<std::string, const EpisodeResult*>>>
      by;
  for (const EpisodeResult& e : report->episodes) {
    const std::string pair = PairKey(e);
    by[e.scenario][e.planner][pair] = &e;
    by["all"][e.planner][pair] = &e;
  }
  std::vector<std::string> groups = scenarios;
  if (scenarios.size() > 1) {
    groups.push_back("all");
  }
  report->summary.clear();
  report->comparisons.clear();
  for (const std::string& scenario : groups) {
    auto& per_planner = by[scenario];
    // Pairs every planner present completed.
    std::set<std::string> common;
    bool first = true;
    for (const std::string& planner : planners) {
      if (!per_planner.count(planner)) {
        continue;
      }
      std::set<std::string> done;
      for (const auto& [pair, e] : per_planner[planner]) {
        if (e->success()) {
          done.insert(pair);
        }
      }
      if (first) {
        common = done;
        first = false;
      } else {
        std::set<std::string> both;
        std::set_intersection(common.begin(), common.end(), done.begin(),
                              done.end(), std::inserter(both, both.begin()));
        common = both;
      }
    }
    for (const std::string& planner : planners) {
      if (!per_planner.count(planner)) {
        continue;
      }
      std::vector<const EpisodeResult*> episodes;
      for (const auto& [pair, e] : per_planner[planner]) {
        episodes.push_back(e);
      }
      report->summary.push_back(Summarize(scenario, planner, episodes, common));
    }
    for (size_t i = 0; i < planners.size(); ++i) {
      for (size_t j = i + 1; j < planners.size(); ++j) {
        if (per_planner.count(planners[i]) && per_planner.count(planners[j])) {
          report->comparisons.push_back(
              Compare(scenario, planners[i], planners[j],
                      per_planner[planners[i]], per_planner[planners[j]]));
        }
      }
    }
  }
}

nlohmann::json ToJson(const Report& report) {
  nlohmann::json j;
  j["schema"] = kReportSchema;
  j["context"] = report.context;
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeResult& e : report.episodes) {
    episodes.push_back(ToJson(e));
  }
  j["episodes"] = std::move(episodes);
  nlohmann::json summary = nlohmann::json::array();
  for (const SummaryRow& r : report.summary) {
    nlohmann::json outcomes = nlohmann::json::object();
    for (const auto& [name, count] : r.outcomes) {
      outcomes[name] = count;
    }
    summary.push_back(
        {{"scenario", r.scenario},
         {"planner", r.planner},
         {"n", r.n},
         {"successes", r.successes},
         {"success_rate", r.success_rate},
         {"success_ci95", {r.success_ci95.first, r.success_ci95.second}},
         {"spl", r.spl},
         {"n_common", r.n_common},
         {"path_length_common_m", r.path_length_common_m},
         {"optimal_length_common_m", r.optimal_length_common_m},
         {"time_to_goal_s", r.time_to_goal_s},
         {"collisions", r.collisions},
         {"outcomes", outcomes},
         {"nonnavigable_m", r.nonnavigable_m},
         {"min_clearance_m", r.min_clearance_m},
         {"jerk_rms", r.jerk_rms},
         {"compute_ms",
          {{"mean", r.compute_mean_ms},
           {"p50", r.compute_p50_ms},
           {"p95", r.compute_p95_ms},
           {"max", r.compute_max_ms}}},
         {"compute_cpu_ms",
          {{"p50", r.compute_cpu_p50_ms}, {"p95", r.compute_cpu_p95_ms}}}});
    if (r.barn_score) {
      summary.back()["barn_score"] = *r.barn_score;
    }
  }
  j["summary"] = std::move(summary);
  nlohmann::json comparisons = nlohmann::json::array();
  for (const Comparison& c : report.comparisons) {
    comparisons.push_back({{"scenario", c.scenario},
                           {"a", c.a},
                           {"b", c.b},
                           {"n_pairs", c.n_pairs},
                           {"both", c.both},
                           {"a_only", c.a_only},
                           {"b_only", c.b_only},
                           {"mcnemar_p", c.mcnemar_p},
                           {"n_common", c.n_common},
                           {"path_median_diff_m", c.path_median_diff_m},
                           {"wilcoxon_p", c.wilcoxon_p}});
  }
  j["comparisons"] = std::move(comparisons);
  return j;
}

Report ReportFromJson(const nlohmann::json& document, const std::string& file) {
  const JsonNode root(document, file, "");
  root.ExpectObject();
  const JsonNode schema = root.At("schema");
  if (schema.String() != kReportSchema) {
    schema.Fail("expected \"" + std::string(kReportSchema) + "\", found \"" +
                schema.String() + "\"");
  }
  Report report;
  if (root.Has("context")) {
    root.At("context").ExpectObject();
    report.context = document["context"];
  }
  const JsonNode episodes = root.At("episodes");
  for (size_t i = 0; i < episodes.ArraySize(); ++i) {
    try {
      report.episodes.push_back(EpisodeResultFromJson(document["episodes"][i]));
    } catch (const std::exception& e) {
      episodes.At(i).Fail(std::string("malformed episode: ") + e.what());
    }
  }
  Summarize(&report);
  return report;
}

Report ReadReport(const std::string& file) {
  return ReportFromJson(ParseJsonFile(file), file);
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), error);
  }
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path, "",
                       "cannot write (temporary file " + temporary + ")");
    }
    out << content;
    out.flush();
    if (!out) {
      throw InputError(path, "", "cannot write");
    }
  }
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw InputError(path, "", "cannot replace the file: " + error.message());
  }
}

void WriteReport(const std::string& path, const Report& report) {
  // Indented for people to read and diff; but trajectories, one number a
  // line, would triple the size of a paper suite's report, so a report
  // that holds them is written compact.
  const bool trajectories =
      std::any_of(report.episodes.begin(), report.episodes.end(),
                  [](const EpisodeResult& e) { return !e.trajectory.empty(); });
  WriteFileAtomically(path, ToJson(report).dump(trajectories ? -1 : 1) + "\n");
}

}  // namespace povbench
