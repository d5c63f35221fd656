# nav-stack: a move_base-like stack on the laser (costmaps, global A*,
# base_local_planner's DWA with the costmap critics, recoveries).
add_library(povbench_navstack costmap.cc costmap_critics.cc footprint_cost.cc
  global_planner.cc local_planner.cc map_grid.cc navstack_planner.cc)
target_link_libraries(povbench_navstack PUBLIC povbench_motion opencv_imgproc)
