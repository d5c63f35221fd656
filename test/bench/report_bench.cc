// BM_ReportParse and BM_ReportWrite: a synthetic report shaped like
// paper-repeats (five planners, 100 pairs, repeats) with a trajectory of
// 235 samples an episode (the paper suite's mean), read as `povbench table`
// and `merge` read it (parse, episodes, summary with its bootstraps) and
// written as `run` and `merge` write it. The argument is the episode count.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "common/json_node.h"
#include "report/report.h"

namespace povbench {
namespace {

EpisodeResult SyntheticEpisode(int index) {
  static const char* kPlanners[] = {"povnav", "povnav+", "i-dwa", "i-dwa+",
                                    "dwa-full"};
  EpisodeResult e;
  e.scenario = "env" + std::to_string(1 + (index / 5) % 5);
  e.pair = (index / 25) % 100;
  e.repeat = index / 2500;
  e.planner = kPlanners[index % 5];
  e.outcome = index % 7 == 0 ? Outcome::kCollision : Outcome::kSuccess;
  e.time_s = 20.0 + index % 13;
  e.path_length_m = 15.0 + 0.01 * (index % 97);
  e.optimal_length_m = 15.0;
  e.spl = e.success() ? e.optimal_length_m / e.path_length_m : 0.0;
  e.min_clearance_m = 0.3;
  e.actions = 235;
  for (int k = 0; k < e.actions; ++k) {
    const double t = 0.1 * k;
    e.compute_hist.Add(0.1 + 0.001 * (k % 50));
    e.compute_cpu_hist.Add(0.1 + 0.001 * (k % 40));
    e.trajectory.push_back({t, 2.0 + 0.5 * t, 3.0 + std::sin(0.2 * t),
                            0.1 * std::cos(0.2 * t), 0.5, 0.02});
  }
  return e;
}

std::string SyntheticReportText(int episodes) {
  Report report;
  for (int i = 0; i < episodes; ++i) {
    report.episodes.push_back(SyntheticEpisode(i));
  }
  Summarize(&report);
  return ToJson(report).dump(-1);
}

void BM_ReportParse(benchmark::State& state) {
  const std::string text = SyntheticReportText(state.range(0));
  for (auto _ : state) {
    Report report =
        ReportFromJson(ParseJsonText(text, "synthetic"), "synthetic");
    benchmark::DoNotOptimize(report.summary.data());
  }
  state.SetBytesProcessed(state.iterations() * text.size());
  state.counters["bytes_an_episode"] =
      static_cast<double>(text.size()) / state.range(0);
}

void BM_ReportWrite(benchmark::State& state) {
  Report report = ReportFromJson(
      ParseJsonText(SyntheticReportText(state.range(0)), "synthetic"),
      "synthetic");
  for (auto _ : state) {
    std::string text = ToJson(report).dump(-1);
    benchmark::DoNotOptimize(text.data());
  }
}

BENCHMARK(BM_ReportParse)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReportWrite)->Arg(500)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace povbench
