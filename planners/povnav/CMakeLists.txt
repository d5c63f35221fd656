add_library(povbench_povnav
  features.cc
  free_space.cc
  goal_corridor.cc
  hog.cc
  objectives.cc
  pareto.cc
  pog.cc
  povnav_config.cc
  povnav_hog.cc
  povnav_planner.cc
  safety_governor.cc
  servo.cc
  visual_path.cc)
target_link_libraries(povbench_povnav PUBLIC povbench_vision povbench_motion)
