# Image-space pieces shared by the vision planners: the visual horizon and the optional mask filter.
add_library(povbench_vision horizon.cc mask_filter.cc)
target_link_libraries(povbench_vision PUBLIC povbench_planner_api)
target_link_libraries(povbench_vision PUBLIC opencv_imgproc)
