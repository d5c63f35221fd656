# The results page's scripts and style are files (report/assets/), made
# string literals at build time (report/page_assets.h).
set(POVBENCH_PAGE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/assets/page.js)
set(POVBENCH_PLOT_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/assets/plots.js)
set(POVBENCH_PAGE_STYLE ${CMAKE_CURRENT_SOURCE_DIR}/assets/page.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
  COMMAND ${CMAKE_COMMAND}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
          -DNAMESPACE=povbench
          -DENTRIES=kPageScript=${POVBENCH_PAGE_SCRIPT},kPlotScript=${POVBENCH_PLOT_SCRIPT},kPageStyle=${POVBENCH_PAGE_STYLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${POVBENCH_PAGE_SCRIPT} ${POVBENCH_PLOT_SCRIPT} ${POVBENCH_PAGE_STYLE}
          ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the results page's script and style")

# Reports: episode results, the outcome and metric tables, summaries,
# statistics, report files, comparison tables and their writers (one per
# format), sample sizes (power), the CI gate and merging. Plain data and
# JSON: no Box2D, no OpenCV, no planners, so any tool can read reports.
add_library(povbench_report
  barn_export.cc
  best_marks.cc
  completeness.cc
  csv_table.cc
  episode_result.cc
  gate.cc
  html_page.cc
  html_table.cc
  latex_table.cc
  long_columns.cc
  long_table.cc
  markdown_table.cc
  metrics.cc
  outcome.cc
  page_data.cc
  page_figures.cc
  pair_estimates.cc
  paired_tests_table.cc
  power.cc
  report.cc
  report_io.cc
  stats.cc
  summary.cc
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
  table.cc
  table_writer.cc
  trajectory_json.cc
  wide_table.cc)
target_include_directories(povbench_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_report PUBLIC povbench_common
  nlohmann_json::nlohmann_json)
