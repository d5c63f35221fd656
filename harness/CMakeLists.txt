# The harness: episodes, metrics, reports, tables, gates, renders and the
# povbench command line. Wires world/ and planners/ together.
add_library(povbench_harness
  cli_args.cc
  fixed_text.cc
  interrupt.cc
  noise_spec.cc
  progress.cc
  provenance.cc
  report.cc
  run_command.cc
  runner.cc
  suite.cc
  table.cc
  stats.cc
  commands.cc
  episode.cc
  episode_result.cc
  import_command.cc
  gate.cc
  label_image.cc
  map_render.cc
  odometry.cc
  planning_render.cc
  prepared_scenario.cc
  render_command.cc
  view_command.cc)
target_include_directories(povbench_harness PUBLIC ${PROJECT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(povbench_harness PUBLIC povbench_world povbench_planners
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio Threads::Threads)
add_dependencies(povbench_harness povbench_build_info)

add_executable(povbench main.cc)
target_link_libraries(povbench PRIVATE povbench_harness)
set_target_properties(povbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
