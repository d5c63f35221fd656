# The episode engine: suites, prepared scenarios, one episode (world,
# sensors, planner, metrics), parallel runs with journal and resume, and
# provenance. Takes options as values and reports progress through a
# callback; knows nothing of the command line.
add_library(povbench_engine
  episode.cc
  episode_stepper.cc
  episode_meter.cc
  episode_worker.cc
  journal.cc
  machine_speed.cc
  perturbation.cc
  prepared_scenario.cc
  provenance.cc
  report_replay.cc
  runner.cc
  scenario_geometry.cc
  suite.cc
  suite_changes.cc)
target_include_directories(povbench_engine PUBLIC ${PROJECT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(povbench_engine PUBLIC povbench_world povbench_planners
  povbench_report Threads::Threads)
add_dependencies(povbench_engine povbench_build_info)
