# The libFuzzer target (clang only; scripts/fuzz configures build-fuzz/).
add_executable(povbench-fuzz-loaders loaders_fuzzer.cc)
target_include_directories(povbench-fuzz-loaders PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench-fuzz-loaders PRIVATE povbench_engine)
target_link_options(povbench-fuzz-loaders PRIVATE -fsanitize=fuzzer)
set_target_properties(povbench-fuzz-loaders PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
