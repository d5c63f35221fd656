#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/episode_result.h"

namespace povbench {

inline constexpr const char* kReportSchema = "povbench.report/1";

// Per (scenario, planner) statistics. Scenario "all" pools every scenario.
struct SummaryRow {
  std::string scenario;
  std::string planner;
  int n = 0;
  int successes = 0;
  double success_rate = 0.0;
  // Wilson when every pair ran once; a cluster bootstrap over pairs when
  // pairs ran several trials (report/pair_estimates.h).
  std::pair<double, double> success_ci95{0.0, 1.0};
  int pairs = 0;    // Distinct start/goal pairs (n counts trials).
  int repeats = 1;  // K: the most trials a pair ran.
  // With K > 1: the share of pairs whose trials ended differently, and
  // pair-level 95 % intervals of SPL, path length (common) and time.
  double sensitivity = 0.0;
  std::map<std::string, std::pair<double, double>, std::less<>> metric_ci95;
  // Pairs every planner of the report completed ("common successes"): the
  // metrics pooled over them compare like with like.
  int n_common = 0;
  std::vector<std::pair<std::string, int>> outcomes;  // Counts by outcome.
  // Each summarised metric (report/metrics.h) by its summary key; absent
  // when no episode had a value (a BARN score outside BARN, say).
  std::map<std::string, double, std::less<>> metrics;
  double compute_mean_ms = 0.0;  // Pooled over every action.
  double compute_p50_ms = 0.0;
  double compute_p95_ms = 0.0;
  double compute_max_ms = 0.0;
  // Thread CPU time of the planner call, pooled: unlike wall time it does
  // not grow when the machine is busy with other work, so CI gates on it.
  double compute_cpu_p50_ms = 0.0;
  double compute_cpu_p95_ms = 0.0;
  // Actions timed in each clock: 0 for reports of before a clock was
  // recorded, whose tables show "-" rather than 0.
  int compute_samples = 0;
  int compute_cpu_samples = 0;

  // The metric of summary key `key`, or 0 when absent.
  double Metric(std::string_view key) const;
  bool HasMetric(std::string_view key) const { return metrics.count(key) > 0; }
};

// Paired tests between two planners on the same pairs of a scenario.
struct Comparison {
  std::string scenario;
  std::string a;
  std::string b;
  int n_pairs = 0;
  int both = 0;
  int a_only = 0;  // Pairs only a completed.
  int b_only = 0;
  double mcnemar_p = 1.0;
  int n_common = 0;                 // Pairs both completed.
  double path_median_diff_m = 0.0;  // Median of a - b over them.
  double wilcoxon_p = 1.0;
  // With repeats (K > 1) the counts above are over trials; the test of
  // record is on the pairs: the mean of a's minus b's per-pair success
  // probability, by a paired sign-flip permutation test.
  int repeats = 1;
  int tested_pairs = 0;
  double pair_success_diff = 0.0;
  double permutation_p = 1.0;
  // Path length on the pairs: each pair's mean over the trials it
  // completed, on the pairs both completed at least once; the mean of a's
  // minus b's, by the same sign-flip permutation test.
  int path_pairs = 0;
  double pair_path_diff_m = 0.0;
  double pair_path_permutation_p = 1.0;
};

struct Report {
  nlohmann::json context = nlohmann::json::object();
  std::vector<EpisodeResult> episodes;
  std::vector<SummaryRow> summary;
  std::vector<Comparison> comparisons;
};

// The key that identifies an episode in a run: scenario, pair, planner,
// repeat (the trial of the pair; 0 in reports from before repeats).
std::string EpisodeKey(const EpisodeResult& e);
std::string EpisodeKey(const std::string& scenario, int pair,
                       const std::string& planner, int repeat);

// The key of a pair of a scenario, shared by every planner's episodes on
// it, whatever the repeat.
std::string PairKey(const std::string& scenario, int pair);
std::string PairKey(const EpisodeResult& e);

// The key of one trial of a pair (pair and repeat), shared by every
// planner's episode on it: the unit of an episode-level paired test.
std::string TrialKey(const EpisodeResult& e);

// Throws InputError naming `file` unless `report` was made by the run with
// `fingerprint` (the same suite and options); `advice` ends the message.
void ExpectSameRun(const Report& report, const std::string& fingerprint,
                   const std::string& file, const std::string& advice);

// Sorts the episodes (scenario and planner in first-seen order as given by
// `context.order` when present, pairs ascending) and recomputes the summary
// and the paired tests.
void Summarize(Report* report);

// Scenario or planner names (`field` "scenarios" or "planners" of
// context.order, `member` the episode's) in first-seen order, seeded from
// context.order when present.
std::vector<std::string> ReportOrder(const Report& report, const char* field,
                                     const std::string EpisodeResult::*member);

// Scenario or planner names of the summary rows (`member` the row's), in
// the order the rows hold them (the summary follows ReportOrder).
std::vector<std::string> SummaryOrder(const Report& report,
                                      const std::string SummaryRow::*member);

nlohmann::json ToJson(const Report& report,
                      TrajectoryForm form = TrajectoryForm::kSamples);
// Throws InputError naming `file` when the document is not a valid
// povbench.report/1 (another schema, a malformed episode).
Report ReportFromJson(const nlohmann::json& document, const std::string& file);
Report ReadReport(const std::string& file);

// Writes through a temporary file in the same directory and a rename, so a
// reader never sees half a report. Throws InputError when it cannot.
void WriteFileAtomically(const std::string& path, const std::string& content);
void WriteReport(const std::string& path, const Report& report,
                 TrajectoryForm form = TrajectoryForm::kSamples);

}  // namespace povbench
