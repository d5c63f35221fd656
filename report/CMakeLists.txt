# Reports: episode results and the metric table, summaries, statistics,
# report files, comparison tables, sample sizes (power), the CI gate and
# merging. Plain data and JSON: no Box2D, no OpenCV, no planners, so any
# tool can read reports.
add_library(povbench_report
  barn_export.cc
  episode_result.cc
  gate.cc
  metrics.cc
  outcome.cc
  pair_estimates.cc
  power.cc
  report.cc
  report_io.cc
  stats.cc
  summary.cc
  html_page.cc
  table.cc
  trajectory_json.cc)
target_include_directories(povbench_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_report PUBLIC povbench_common
  nlohmann_json::nlohmann_json)
