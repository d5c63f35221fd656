# A planner plugin built outside the povbench tree, as a user would: only
# the installed package (find_package(povbench)) and the plugin's source.
# test/package/build_example_plugin.sh configures it against a fresh
# `cmake --install` prefix with the example plugin's source.
cmake_minimum_required(VERSION 3.22)
project(povbench_example_plugin LANGUAGES CXX)

set(PLUGIN_SOURCE "" CACHE FILEPATH "the plugin's source file")
if(NOT EXISTS "${PLUGIN_SOURCE}")
  message(FATAL_ERROR "PLUGIN_SOURCE: no such file: '${PLUGIN_SOURCE}'")
endif()

find_package(povbench 0.1 REQUIRED)
message(STATUS "povbench ${povbench_VERSION} (plugin ABI "
  "${povbench_PLUGIN_ABI_VERSION}) from ${povbench_DIR}")

add_library(my_planner SHARED ${PLUGIN_SOURCE})
target_compile_features(my_planner PRIVATE cxx_std_17)
target_link_libraries(my_planner PRIVATE povbench::plugin_abi)
