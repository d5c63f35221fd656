#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "common/json_node.h"
#include "report/metrics.h"
#include "report/report.h"
#include <unistd.h>

namespace povbench {

namespace {

nlohmann::json SummaryJson(const SummaryRow& r) {
  nlohmann::json outcomes = nlohmann::json::object();
  for (const auto& [name, count] : r.outcomes) {
    outcomes[name] = count;
  }
  nlohmann::json j = {
      {"scenario", r.scenario},
      {"planner", r.planner},
      {"n", r.n},
      {"successes", r.successes},
      {"success_rate", r.success_rate},
      {"success_ci95", {r.success_ci95.first, r.success_ci95.second}},
      {"n_common", r.n_common},
      {"pairs", r.pairs},
      {"repeats", r.repeats},
      {"outcomes", outcomes},
      {"compute_ms",
       {{"mean", r.compute_mean_ms},
        {"p50", r.compute_p50_ms},
        {"p95", r.compute_p95_ms},
        {"max", r.compute_max_ms}}},
      {"compute_cpu_ms",
       {{"p50", r.compute_cpu_p50_ms}, {"p95", r.compute_cpu_p95_ms}}}};
  if (r.repeats > 1) {
    j["sensitivity"] = r.sensitivity;
    for (const auto& [key, ci] : r.metric_ci95) {
      j["ci95"][key] = {ci.first, ci.second};
    }
  }
  for (const auto& [key, value] : r.metrics) {
    const MetricDef* m = FindMetric(key);
    if (m != nullptr && m->decimals == 0) {
      j[key] = static_cast<int>(std::lround(value));  // A count.
    } else {
      j[key] = value;
    }
  }
  return j;
}

}  // namespace

nlohmann::json ToJson(const Report& report, TrajectoryForm form) {
  nlohmann::json j;
  j["schema"] = kReportSchema;
  j["context"] = report.context;
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeResult& e : report.episodes) {
    episodes.push_back(ToJson(e, form));
  }
  j["episodes"] = std::move(episodes);
  nlohmann::json summary = nlohmann::json::array();
  for (const SummaryRow& r : report.summary) {
    summary.push_back(SummaryJson(r));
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
    if (c.repeats > 1) {
      comparisons.back()["repeats"] = c.repeats;
      comparisons.back()["tested_pairs"] = c.tested_pairs;
      comparisons.back()["pair_success_diff"] = c.pair_success_diff;
      comparisons.back()["permutation_p"] = c.permutation_p;
      comparisons.back()["path_pairs"] = c.path_pairs;
      comparisons.back()["pair_path_diff_m"] = c.pair_path_diff_m;
      comparisons.back()["pair_path_permutation_p"] = c.pair_path_permutation_p;
    }
  }
  j["comparisons"] = std::move(comparisons);
  j["metrics"] = MetricTableJson();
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
  return ReportFromJson(ParseJsonFile(file, kMaxReportFileBytes), file);
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const std::filesystem::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), error);
  }
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  std::error_code is_dir;
  if (std::filesystem::is_directory(target, is_dir)) {
    throw InputError(path, "", "is a directory; give a file name");
  }
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path, "",
                       "cannot write (temporary file " + temporary +
                           "): " + std::strerror(errno));
    }
    out << content;
    out.flush();
    if (!out) {
      // A full disk: no half-written temporary is left behind.
      const std::string why = std::strerror(errno);
      out.close();
      std::filesystem::remove(temporary, error);
      throw InputError(path, "", "cannot write: " + why);
    }
  }
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw InputError(path, "", "cannot replace the file: " + error.message());
  }
}

void WriteReport(const std::string& path, const Report& report,
                 TrajectoryForm form) {
  // Indented for people to read and diff; but trajectories, one number a
  // line, would triple the size of a paper suite's report, so a report
  // that holds them is written compact.
  const bool trajectories =
      std::any_of(report.episodes.begin(), report.episodes.end(),
                  [](const EpisodeResult& e) { return !e.trajectory.empty(); });
  WriteFileAtomically(path,
                      ToJson(report, form).dump(trajectories ? -1 : 1) + "\n");
}

}  // namespace povbench
