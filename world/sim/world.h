#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "world/geometry/geometry.h"
#include "world/geometry/pose2.h"
#include "world/geometry/shape.h"
#include "world/scenario/scenario.h"

class b2Body;
class b2Fixture;
class b2World;

namespace povbench {

// What a fixture of the Box2D world stands for, for the camera and for
// reference planners. Walls come after the scenario's obstacles.
struct BodyTag {
  uint8_t class_id = 0;
  double height = 0.0;
  bool is_robot = false;
};

// An obstacle's current geometry in the world frame: one convex piece
// (a circle, or a polygon of at most Box2D's 8 vertices, whose reference
// point is Box2D's centroid).
struct ObstaclePiece {
  Shape shape;
  uint8_t class_id = 0;
  double height = 0.0;
  int obstacle = -1;  // Index in Scenario::obstacles; -1 for walls.
};

// One episode's Box2D world: static obstacles and walls, kinematic moving
// obstacles on their waypoint paths, and the robot as a dynamic box whose
// velocity is set to the commanded unicycle velocity (within the
// acceleration limits) at every physics step.
//
// Collisions are Box2D contacts. Box2D keeps a skin of b2_polygonRadius
// (1 cm) around polygons, so a contact begins when the footprint comes
// within 1 cm of a circle or 2 cm of a polygon; Clearance() is the exact
// distance between the true shapes.
class World {
 public:
  World(const Scenario& scenario, const Pose2& start);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances one physics step (1 / physics_rate) under the command.
  void Step(double v_command, double omega_command);

  double time() const { return time_; }
  int steps() const { return steps_; }
  double physics_dt() const { return dt_; }
  Pose2 robot_pose() const;
  // Velocity along the body x axis and yaw rate, as odometry measures them.
  double measured_v() const;
  double measured_omega() const;
  // The velocity the robot was last driven at (after acceleration limits).
  double applied_v() const { return applied_v_; }
  double applied_omega() const { return applied_omega_; }

  bool touching() const { return touching_ > 0; }
  int contacts_begun() const { return contacts_begun_; }

  // Exact distance from the footprint to the nearest obstacle or wall; +inf
  // when the world has neither.
  double Clearance() const;

  // Current geometry of every obstacle piece and wall within `radius` of
  // `center` (by distance to the piece).
  std::vector<ObstaclePiece> ObstaclesNear(const Eigen::Vector2d& center,
                                           double radius) const;

  const Scenario& scenario() const { return scenario_; }
  const b2World& box2d() const { return *world_; }
  // The tag of a fixture (class, height, robot or not).
  const BodyTag& TagOf(const b2Fixture* fixture) const;
  double max_obstacle_height() const { return max_height_; }

 private:
  class ContactCounter;

  void CreateWalls();
  void CreateObstacle(size_t index);
  void CreateRobot(const Pose2& start);
  void MoveObstacles();
  ObstaclePiece ShapeOf(const b2Fixture* fixture) const;

  const Scenario& scenario_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactCounter> contacts_;
  b2Body* robot_ = nullptr;
  b2Fixture* robot_fixture_ = nullptr;
  std::vector<BodyTag> tags_;  // Index = fixture user data.
  std::vector<int> tag_obstacle_;
  std::vector<std::pair<b2Body*, size_t>> movers_;  // Body, obstacle index.
  double dt_;
  double time_ = 0.0;
  int steps_ = 0;
  double applied_v_ = 0.0;
  double applied_omega_ = 0.0;
  int touching_ = 0;
  int contacts_begun_ = 0;
  double max_height_ = 0.0;
};

// Where a moving obstacle's reference point is at time t: from its initial
// centre to the first waypoint, then round the waypoints (loop) or back and
// forth along them.
Eigen::Vector2d MotionPosition(const Eigen::Vector2d& start,
                               const Motion& motion, double t);

}  // namespace povbench
