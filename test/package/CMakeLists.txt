# The installed package works outside the tree: installs this build into a
# temporary prefix, builds the example plugin against it with
# find_package(povbench) and loads it with the installed binary (a few
# seconds). Needs the povbench binary built: ctest after a full build.
add_test(NAME PackageBuildsExamplePlugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_example_plugin.sh
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND}
          ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(PackageBuildsExamplePlugin PROPERTIES TIMEOUT 120)
