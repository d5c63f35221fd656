# Footprint geometry, obstacle fields and arc roll-outs, shared by the DWA
# planners and POVNav's safety governor.
add_library(povbench_motion arc.cc footprint_distance.cc obstacle_field.cc
            point_memory.cc)
target_link_libraries(povbench_motion PUBLIC povbench_planner_api)
