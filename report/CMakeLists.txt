# The results page's script and style are files (report/assets/), made
# string literals at build time (report/page_assets.h).
set(POVBENCH_PAGE_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/assets/page.js)
set(POVBENCH_PAGE_STYLE ${CMAKE_CURRENT_SOURCE_DIR}/assets/page.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
  COMMAND ${CMAKE_COMMAND}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
          -DNAMESPACE=povbench
          -DENTRIES=kPageScript=${POVBENCH_PAGE_SCRIPT},kPageStyle=${POVBENCH_PAGE_STYLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${POVBENCH_PAGE_SCRIPT} ${POVBENCH_PAGE_STYLE}
          ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the results page's script and style")

# Reports: episode results and the metric table, summaries, statistics,
# report files, comparison tables, sample sizes (power), the CI gate and
# merging. Plain data and JSON: no Box2D, no OpenCV, no planners, so any
# tool can read reports.
add_library(povbench_report
  barn_export.cc
  episode_result.cc
  gate.cc
  metrics.cc
  pair_estimates.cc
  power.cc
  report.cc
  report_io.cc
  stats.cc
  summary.cc
  html_page.cc
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc
  table.cc
  trajectory_json.cc)
target_include_directories(povbench_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_report PUBLIC povbench_common
  nlohmann_json::nlohmann_json)
