# Pictures: label images with legends, top-down maps with trajectories and
# planning images with a planner's trace, laser scans.
add_library(povbench_render
  label_image.cc
  laser_render.cc
  map_render.cc
  planning_render.cc)
target_include_directories(povbench_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_render PUBLIC povbench_world
  povbench_planner_api opencv_core opencv_imgproc opencv_imgcodecs)
