# GoogleTest suite (folders mirror the source tree) and the Google Benchmark
# binary. Both are built by scripts/test; ctest runs every test.
find_package(GTest REQUIRED)

file(GLOB_RECURSE POVBENCH_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/world/*_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/planners/*_test.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/harness/*_test.cc)

if(POVBENCH_BUILD_TESTS)
  add_executable(povbench-tests ${POVBENCH_TEST_SOURCES} test_support.cc)
  target_include_directories(povbench-tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(povbench-tests PRIVATE povbench_harness
    GTest::gtest GTest::gtest_main GTest::gmock)
  # A plugin of another ABI version, for the plugin loader's test.
  add_library(povbench_bad_abi_plugin SHARED planners/bad_abi_plugin.cc)
  target_compile_definitions(povbench-tests PRIVATE
    POVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POVBENCH_BINARY="$<TARGET_FILE:povbench>"
    POVBENCH_PLUGIN_PATH="$<TARGET_FILE:povbench_goal_seeker>"
    POVBENCH_BAD_PLUGIN_PATH="$<TARGET_FILE:povbench_bad_abi_plugin>")
  add_dependencies(povbench-tests povbench povbench_goal_seeker
    povbench_bad_abi_plugin)
  set_target_properties(povbench-tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # POVNav's stages again under UBSan (with float division by zero trapped):
  # the POG and the other stages must not divide by zero anywhere. Built
  # from the sources with the sanitizer, beside the normal build.
  file(GLOB POVBENCH_UBSAN_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/planners/povnav/*.cc
    ${PROJECT_SOURCE_DIR}/planners/vision/*.cc
    ${PROJECT_SOURCE_DIR}/planners/motion/*.cc
    ${PROJECT_SOURCE_DIR}/planners/params.cc
    ${PROJECT_SOURCE_DIR}/world/camera_model.cc)
  add_executable(povbench-povnav-ubsan planners/povnav_stages_test.cc
    ${POVBENCH_UBSAN_SOURCES})
  target_include_directories(povbench-povnav-ubsan PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(povbench-povnav-ubsan PRIVATE
    -fsanitize=undefined,float-divide-by-zero -fno-sanitize-recover=all -g)
  target_link_options(povbench-povnav-ubsan PRIVATE
    -fsanitize=undefined,float-divide-by-zero)
  target_link_libraries(povbench-povnav-ubsan PRIVATE povbench_common
    opencv_core opencv_imgproc Eigen3::Eigen GTest::gtest GTest::gtest_main)
  set_target_properties(povbench-povnav-ubsan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME PovNavStagesUnderUbsan COMMAND povbench-povnav-ubsan)

  include(GoogleTest)
  gtest_discover_tests(povbench-tests DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

if(POVBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB POVBENCH_BENCH_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(povbench-bench ${POVBENCH_BENCH_SOURCES})
  target_include_directories(povbench-bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(povbench-bench PRIVATE povbench_harness
    benchmark::benchmark)
  target_compile_definitions(povbench-bench PRIVATE
    POVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(povbench-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
