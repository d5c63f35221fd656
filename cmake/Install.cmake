# What `cmake --install build --prefix P` puts in P:
#   bin/povbench                              the command line
#   include/povbench/plugin_abi.h             the plugin C ABI (plain C)
#   share/povbench/scenarios/                 the scenarios and suites
#   lib/cmake/povbench/povbenchConfig.cmake   find_package(povbench), with
#     povbenchConfigVersion.cmake and povbenchTargets.cmake, exporting
#     povbench::plugin_abi (header only: the include directory)
# so that a planner plugin builds outside the tree with
#   find_package(povbench 0.1 REQUIRED)
#   target_link_libraries(my_planner PRIVATE povbench::plugin_abi)
# and runs with `P/bin/povbench run ... --plugin libmy_planner.so`.
# test/package/ builds the example plugin exactly that way.
include(CMakePackageConfigHelpers)

set(POVBENCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/povbench)

install(TARGETS povbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/planners/api/plugin_abi.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/povbench)
install(TARGETS povbench_plugin_abi EXPORT povbenchTargets)
install(EXPORT povbenchTargets NAMESPACE povbench::
  DESTINATION ${POVBENCH_CMAKE_DIR})

# The ABI version the header declares, for plugins that want to check it at
# configure time (povbench_PLUGIN_ABI_VERSION).
file(STRINGS ${PROJECT_SOURCE_DIR}/planners/api/plugin_abi.h _abi_line
  REGEX "^#define POVBENCH_PLUGIN_ABI_VERSION ")
string(REGEX REPLACE ".*VERSION ([0-9]+)u.*" "\\1" POVBENCH_PLUGIN_ABI_VERSION
  "${_abi_line}")

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/povbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/povbenchConfig.cmake
  INSTALL_DESTINATION ${POVBENCH_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_INCLUDEDIR)
# Before 1.0 a minor version may change what plugins see; the package holds
# only a header, so any architecture may use it.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/povbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/povbenchConfig.cmake
  ${PROJECT_BINARY_DIR}/povbenchConfigVersion.cmake
  DESTINATION ${POVBENCH_CMAKE_DIR})

# The scenarios and suites, so that an installed `povbench` finds its
# default suite (app/data_paths.h: BIN/../share/povbench/scenarios/...).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios
  DESTINATION ${CMAKE_INSTALL_DATADIR}/povbench)
