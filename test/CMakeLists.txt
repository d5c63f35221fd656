# GoogleTest suite (folders mirror the source tree) and the Google Benchmark
# binary. Both are built by scripts/test; ctest runs every test.
find_package(GTest REQUIRED)

if(POVBENCH_BUILD_TESTS)
  include(GoogleTest)
  # Helpers every test binary shares: scenarios from JSON, test episodes,
  # running the povbench binary.
  add_library(povbench_test_support STATIC test_support.cc)
  target_include_directories(povbench_test_support PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(povbench_test_support PUBLIC povbench_engine
    GTest::gtest GTest::gmock)
  target_compile_definitions(povbench_test_support PUBLIC
    POVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POVBENCH_BINARY="$<TARGET_FILE:povbench>"
    POVBENCH_PLUGIN_PATH="$<TARGET_FILE:povbench_goal_seeker>"
    POVBENCH_BAD_PLUGIN_PATH="$<TARGET_FILE:povbench_bad_abi_plugin>")
  # A plugin of another ABI version, for the plugin loader's test.
  add_library(povbench_bad_abi_plugin SHARED planners/registry/bad_abi_plugin.cc)

  # One test binary per library, its tests laid out like its sources.
  function(povbench_test_binary name folder)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS
      ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE povbench_test_support ${ARGN}
      GTest::gtest_main)
    add_dependencies(${name} povbench povbench_goal_seeker
      povbench_bad_abi_plugin)
    set_target_properties(${name} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endfunction()
  povbench_test_binary(povbench-world-tests world)
  # The camera as it was before it was made faster, the reference the
  # renderer must match pixel for pixel
  # (test/world/sensors/reference_camera_test.cc).
  target_sources(povbench-world-tests PRIVATE
    world/sensors/reference_camera_renderer.cc)
  target_link_libraries(povbench-world-tests PRIVATE box2d::box2d)
  povbench_test_binary(povbench-planners-tests planners)
  povbench_test_binary(povbench-report-tests report)
  povbench_test_binary(povbench-engine-tests engine)
  povbench_test_binary(povbench-render-tests render povbench_render)
  povbench_test_binary(povbench-app-tests app povbench_app)
  # Mozilla's PDF.js (Debian's libjs-pdf, which scripts/setup installs):
  # headless Chromium has no PDF viewer, so the vector render test draws
  # the PDFs it writes with PDF.js in the browser.
  find_path(POVBENCH_PDFJS_DIR pdf.js PATHS /usr/share/javascript/pdf/build
    NO_DEFAULT_PATH)
  if(NOT POVBENCH_PDFJS_DIR)
    message(WARNING "PDF.js not found (apt-get install libjs-pdf): the PDF "
      "render test will fail")
    set(POVBENCH_PDFJS_DIR /usr/share/javascript/pdf/build)
  endif()
  target_compile_definitions(povbench-app-tests PRIVATE
    POVBENCH_PDFJS_DIR="${POVBENCH_PDFJS_DIR}")
  # Bad inputs and misbehaving planners (docs/reliability.md): plugins that
  # crash, hang, exit or exhaust memory on purpose, and one whose planner
  # list is NULL.
  foreach(plugin misbehaving null_list)
    add_library(povbench_${plugin}_plugin SHARED
      reliability/${plugin}_plugin.cc)
    target_link_libraries(povbench_${plugin}_plugin PRIVATE
      povbench::plugin_abi)
  endforeach()
  povbench_test_binary(povbench-reliability-tests reliability povbench_app)
  add_dependencies(povbench-reliability-tests povbench_misbehaving_plugin
    povbench_null_list_plugin)
  target_compile_definitions(povbench-reliability-tests PRIVATE
    POVBENCH_MISBEHAVING_PLUGIN_PATH="$<TARGET_FILE:povbench_misbehaving_plugin>"
    POVBENCH_NULL_LIST_PLUGIN_PATH="$<TARGET_FILE:povbench_null_list_plugin>")

  # POVNav's stages again under UBSan (with float division by zero trapped):
  # the POG and the other stages must not divide by zero anywhere. Built
  # from the sources with the sanitizer, beside the normal build.
  file(GLOB POVBENCH_UBSAN_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/planners/povnav/*.cc
    ${PROJECT_SOURCE_DIR}/planners/povnav/authors/*.cc
    ${PROJECT_SOURCE_DIR}/planners/vision/*.cc
    ${PROJECT_SOURCE_DIR}/planners/motion/*.cc
    ${PROJECT_SOURCE_DIR}/planners/api/params.cc
    ${PROJECT_SOURCE_DIR}/world/sensors/camera_model.cc
    ${PROJECT_SOURCE_DIR}/world/geometry/*.cc)
  add_executable(povbench-povnav-ubsan planners/povnav/povnav_stages_test.cc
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
endif()

if(POVBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB POVBENCH_BENCH_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
  add_executable(povbench-bench ${POVBENCH_BENCH_SOURCES})
  target_include_directories(povbench-bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(povbench-bench PRIVATE povbench_engine
    benchmark::benchmark)
  target_compile_definitions(povbench-bench PRIVATE
    POVBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(povbench-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

if(POVBENCH_BUILD_TESTS)
  # Checks beside the GoogleTest suite, run by ctest (and so scripts/test):
  # the installed package builds the example plugin outside the tree, every
  # tracked .cc/.h is clang-formatted, and the committed scenarios, suites,
  # reports and docs/formats.md examples match docs/schemas/ (Debian's
  # python3 with python3-jsonschema, which scripts/setup installs).
  add_subdirectory(package)
  add_subdirectory(style)
  add_test(NAME FormatSchemas
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/formats/check_schemas.py
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(FormatSchemas PROPERTIES TIMEOUT 120)
  # The readings study's generalisation maps stay exactly as they were when
  # they first ran (scenarios/readings/README.md).
  add_test(NAME ReadingsMapsUnchanged
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/make_readings_maps --check)
  # The README's recipe for gating one's own planner, run as written.
  add_test(NAME ReadmeCiRecipe
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/readme_ci_recipe.sh
            ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(ReadmeCiRecipe PROPERTIES TIMEOUT 300)
  # The Python module (python/, docs/python.md) under Debian's interpreter:
  # Python planners against the C++ plugin, observation views, errors,
  # reports as DataFrames, Env and VectorEnv (test/python/).
  if(POVBENCH_PYTHON_MODULE)
    add_test(NAME PovbenchPython
      COMMAND /usr/bin/python3 -m unittest -v test_povbench
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(PovbenchPython PROPERTIES TIMEOUT 180
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/examples/python;POVBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};POVBENCH_BUILD_DIR=${CMAKE_BINARY_DIR}")
  endif()
  # The CI gate's own flake check (reruns of the same code pass, a 10-point
  # regression fails, over many perturbation seeds) builds and runs suites
  # for minutes: it is scripts/check-gate-flakes, run outside ctest before
  # a change to the gate or its rules (docs/reliability.md).
endif()
