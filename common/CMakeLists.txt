# Small pieces every folder uses: input errors, strict JSON reading,
# reproducible random streams and numbers formatted for people. Knows
# nothing of Box2D, OpenCV or planners.
add_library(povbench_common
  fixed_text.cc
  input_error.cc
  json_guard.cc
  json_node.cc
  output_lock.cc
  read_file.cc
  palette.cc
  random.cc
  scenario_geometry.cc
  utf8.cc)
target_include_directories(povbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
