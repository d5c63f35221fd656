# The libFuzzer targets (clang only; scripts/fuzz configures build-fuzz/):
# the scenario and suite loaders, the report reader (table, gate, merge),
# the Gazebo importer and the BARN .npy reader, each linked to the one
# library it fuzzes.
foreach(target_and_library loaders:povbench_engine report:povbench_report
        gazebo:povbench_world npy:povbench_world)
  string(REPLACE ":" ";" parts ${target_and_library})
  list(GET parts 0 target)
  list(GET parts 1 library)
  add_executable(povbench-fuzz-${target} ${target}_fuzzer.cc)
  target_include_directories(povbench-fuzz-${target} PRIVATE
    ${PROJECT_SOURCE_DIR})
  target_link_libraries(povbench-fuzz-${target} PRIVATE ${library})
  target_link_options(povbench-fuzz-${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(povbench-fuzz-${target} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
