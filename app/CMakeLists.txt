# The povbench command line: main, one file per command, argument parsing,
# the progress bar and interrupts. The only folder that knows option names.
add_library(povbench_app
  cli_args.cc
  command_spec.cc
  commands.cc
  data_paths.cc
  did_you_mean.cc
  export_command.cc
  gate_command.cc
  html_command.cc
  import_barn_command.cc
  import_command.cc
  interrupt.cc
  merge_command.cc
  output_path.cc
  planners_command.cc
  plugins.cc
  power_command.cc
  python_planners.cc
  progress.cc
  render_command.cc
  render_replay.cc
  render_video.cc
  run_command.cc
  table_command.cc
  table_options.cc
  view_command.cc)
target_include_directories(povbench_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_app PUBLIC povbench_engine povbench_render
  povbench_report opencv_videoio ${CMAKE_DL_LIBS})

add_executable(povbench main.cc)
target_link_libraries(povbench PRIVATE povbench_app)
set_target_properties(povbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
