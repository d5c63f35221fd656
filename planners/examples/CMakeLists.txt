# An example external planner, loaded at run time with --plugin. Built the
# way a plugin outside the tree is (test/package/ checks exactly that): it
# sees only povbench::plugin_abi, never the rest of the sources.
add_library(povbench_goal_seeker SHARED goal_seeker_plugin.cc)
target_link_libraries(povbench_goal_seeker PRIVATE povbench::plugin_abi)
set_target_properties(povbench_goal_seeker PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
