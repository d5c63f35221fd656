# Planners: api/ (observation, action, trace, parameters: what a planner
# sees), one library per planner folder, and registry/ (the built-in table
# and the plugin loader). Knows the camera model and the geometry of
# world/, never Box2D or the simulation.
add_library(povbench_planner_api api/params.cc)
target_include_directories(povbench_planner_api PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_planner_api PUBLIC povbench_common
  povbench_geometry povbench_camera_model opencv_core Eigen3::Eigen
  nlohmann_json::nlohmann_json)

# The plugin C ABI (api/plugin_abi.h, plain C) as the header-only target
# povbench::plugin_abi, the one target an out-of-tree plugin links to (the
# installed package exports it; cmake/Install.cmake). Plugins include it as
# "povbench/plugin_abi.h": in the tree from a build-tree copy of the one real
# header, re-copied whenever it changes (configure_file re-runs CMake).
configure_file(api/plugin_abi.h
  ${PROJECT_BINARY_DIR}/include/povbench/plugin_abi.h COPYONLY)
add_library(povbench_plugin_abi INTERFACE)
add_library(povbench::plugin_abi ALIAS povbench_plugin_abi)
target_include_directories(povbench_plugin_abi INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(povbench_plugin_abi PROPERTIES EXPORT_NAME plugin_abi)

add_subdirectory(vision)
add_subdirectory(motion)
add_subdirectory(povnav)
add_subdirectory(dwa)
add_subdirectory(idwa)
add_subdirectory(navstack)
add_subdirectory(examples)

add_library(povbench_planners registry/builtin_planners.cc
  registry/plugin_loader.cc registry/plugin_metadata.cc registry/registry.cc)
target_link_libraries(povbench_planners PUBLIC povbench_planner_api
  povbench_povnav povbench_dwa povbench_idwa povbench_navstack ${CMAKE_DL_LIBS})
