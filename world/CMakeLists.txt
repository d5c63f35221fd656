# The simulated world, in layers: geometry/ (plain 2-D geometry, shapes and
# the robot's spec), scenario/ (the scenario format and its generator),
# sim/ (the Box2D world, terrain, shortest reference paths, pairs),
# sensors/ (the camera model and renderer, segmentation and odometry
# models) and import/ (Gazebo worlds). Knows nothing of planners or the
# engine; the only folder that includes Box2D (in sim/ and sensors/).

# Box2D-free pieces that planners may link: geometry and the camera model.
add_library(povbench_geometry geometry/geometry.cc geometry/pose2.cc
  geometry/robot_spec.cc geometry/shape.cc)
target_include_directories(povbench_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_geometry PUBLIC Eigen3::Eigen povbench_common)

add_library(povbench_camera_model sensors/camera_model.cc)
target_include_directories(povbench_camera_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_camera_model PUBLIC Eigen3::Eigen)

add_library(povbench_world
  import/gazebo_import.cc
  import/npy.cc
  import/sdf_reader.cc
  scenario/poisson_disk.cc
  scenario/scenario.cc
  scenario/scenario_format.cc
  scenario/scenario_readers.cc
  scenario/semantic_classes.cc
  sensors/camera_renderer.cc
  sensors/navigability_mask.cc
  sensors/laser_scanner.cc
  sensors/obstacle_fan.cc
  sensors/odometry.cc
  sensors/segmentation.cc
  sensors/sensor_specs.cc
  sim/pairs.cc
  sim/shortest_path.cc
  sim/shortest_path_search.cc
  sim/terrain_map.cc
  sim/world.cc)
target_include_directories(povbench_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_world
  PUBLIC povbench_common povbench_geometry povbench_camera_model opencv_core
         Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE box2d::box2d pugixml::pugixml)
