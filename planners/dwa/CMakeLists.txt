# The DWA core shared by i-DWA and the full-knowledge DWA, and the latter.
add_library(povbench_dwa critics.cc dwa_core.cc dwa_params.cc dwa_planner.cc)
target_link_libraries(povbench_dwa PUBLIC povbench_motion)
