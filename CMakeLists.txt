cmake_minimum_required(VERSION 3.22)
project(povbench VERSION 0.1.0 LANGUAGES C CXX)

# povbench: a benchmark harness for mapless visual navigation.
# Layout (docs/architecture.md): common/ -> world/ -> planners/ -> engine/,
# report/ (plain data), render/, app/ (the command line); one library per
# folder, every dependency from Debian packages via find_package.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POVBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POVBENCH_BUILD_BENCHMARKS "Build the Google Benchmark binary" ON)
option(POVBENCH_SANITIZE "Build with ASan and UBSan (tests only)" OFF)
option(POVBENCH_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# A switch on an enum with no `default:` must name every value: a new
# ShapeKind (world/geometry/shape.h) stops the build at each place that
# must handle it.
add_compile_options(-Werror=switch)
if(POVBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-divide-by-zero
                      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-divide-by-zero)
endif()

if(POVBENCH_FUZZ)
  # Coverage instrumentation everywhere; the fuzzer's main only in test/fuzz.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_package(box2d 2.4 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(pugixml REQUIRED)
find_package(Threads REQUIRED)

# Build provenance (git commit, compiler, library versions) is regenerated on
# every build so that reports never carry a stale commit.
add_custom_target(povbench_build_info ALL
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/povbench/build_info.h
          -DPOVBENCH_VERSION=${PROJECT_VERSION}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID}
          -DCOMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}
          -DBOX2D_VERSION=${box2d_VERSION}
          -DOPENCV_VERSION=${OpenCV_VERSION}
          -DEIGEN_VERSION=${Eigen3_VERSION}
          -DJSON_VERSION=${nlohmann_json_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/povbench/build_info.h
  COMMENT "Recording build provenance")

add_subdirectory(common)
add_subdirectory(world)
add_subdirectory(planners)
add_subdirectory(report)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(python)
# `cmake --install build --prefix P`: the povbench binary and the plugin
# package (find_package(povbench) -> povbench::plugin_abi).
include(cmake/Install.cmake)

if(POVBENCH_BUILD_TESTS OR POVBENCH_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(test)
endif()
if(POVBENCH_FUZZ)
  add_subdirectory(test/fuzz)
endif()
