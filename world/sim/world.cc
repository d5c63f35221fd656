#include "world/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

namespace povbench {

using Eigen::Vector2d;

namespace {

b2Vec2 ToB2(const Vector2d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y())};
}

Vector2d FromB2(const b2Vec2& p) {
  return {p.x, p.y};
}

// Path length of a polyline.
double Length(const std::vector<Vector2d>& points, bool closed) {
  double total = 0.0;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    total += (points[i + 1] - points[i]).norm();
  }
  if (closed && points.size() > 1) {
    total += (points.front() - points.back()).norm();
  }
  return total;
}

// The point at arc length s along a polyline (clamped to its ends).
Vector2d AlongPolyline(const std::vector<Vector2d>& points, double s) {
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const double seg = (points[i + 1] - points[i]).norm();
    if (s <= seg && seg > 0.0) {
      return points[i] + (s / seg) * (points[i + 1] - points[i]);
    }
    s -= seg;
  }
  return points.back();
}

}  // namespace

Vector2d MotionPosition(const Vector2d& start, const Motion& motion, double t) {
  const double travelled = motion.speed * std::max(t, 0.0);
  const double lead_in = (motion.waypoints.front() - start).norm();
  if (travelled <= lead_in) {
    return lead_in > 0.0 ? start + (travelled / lead_in) *
                                       (motion.waypoints.front() - start)
                         : start;
  }
  double s = travelled - lead_in;
  const std::vector<Vector2d>& w = motion.waypoints;
  if (w.size() == 1) {
    return w.front();
  }
  if (motion.loop) {
    std::vector<Vector2d> closed = w;
    closed.push_back(w.front());
    const double period = Length(w, true);
    return AlongPolyline(closed, std::fmod(s, period));
  }
  const double length = Length(w, false);
  if (length <= 0.0) {
    return w.front();
  }
  s = std::fmod(s, 2.0 * length);
  return AlongPolyline(w, s <= length ? s : 2.0 * length - s);
}

class World::ContactCounter : public b2ContactListener {
 public:
  explicit ContactCounter(World* world) : world_(world) {}

  void BeginContact(b2Contact* contact) override {
    if (InvolvesRobot(contact)) {
      ++world_->touching_;
      ++world_->contacts_begun_;
    }
  }
  void EndContact(b2Contact* contact) override {
    if (InvolvesRobot(contact)) {
      --world_->touching_;
    }
  }

 private:
  bool InvolvesRobot(b2Contact* contact) const {
    return contact->GetFixtureA() == world_->robot_fixture_ ||
           contact->GetFixtureB() == world_->robot_fixture_;
  }

  World* world_;
};

namespace {

// The fixtures of one obstacle shape on its body.
void CreateShapeFixtures(const Shape& shape, b2FixtureDef* fixture,
                         b2Body* body) {
  switch (shape.kind()) {
    case ShapeKind::kCircle: {
      b2CircleShape circle;
      circle.m_radius = static_cast<float>(shape.radius());
      fixture->shape = &circle;
      body->CreateFixture(fixture);
      return;
    }
    case ShapeKind::kBox:
    case ShapeKind::kPolygon:
      // Box2D polygons are convex with at most 8 vertices, in the body's
      // frame.
      for (const Polygon& piece : shape.ConvexPieces()) {
        std::vector<b2Vec2> vertices;
        for (const Vector2d& p : piece) {
          vertices.push_back(ToB2(p - shape.center()));
        }
        b2PolygonShape polygon;
        polygon.Set(vertices.data(), static_cast<int32>(vertices.size()));
        fixture->shape = &polygon;
        body->CreateFixture(fixture);
      }
      return;
  }
}

}  // namespace

World::World(const Scenario& scenario, const Pose2& start)
    : scenario_(scenario),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      contacts_(std::make_unique<ContactCounter>(this)),
      dt_(1.0 / scenario.robot.physics_rate) {
  world_->SetContactListener(contacts_.get());
  tags_.push_back({0, 0.0, true});  // Tag 0: the robot.
  tag_obstacle_.push_back(-1);
  for (size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    CreateObstacle(i);
  }
  CreateWalls();
  CreateRobot(start);
}

World::~World() = default;

void World::CreateObstacle(size_t index) {
  const Obstacle& o = scenario_.obstacles[index];
  b2BodyDef def;
  def.type = o.is_moving() ? b2_kinematicBody : b2_staticBody;
  def.position = ToB2(o.shape.center());
  b2Body* body = world_->CreateBody(&def);
  const uintptr_t tag = tags_.size();
  tags_.push_back({o.class_id, o.height, false});
  tag_obstacle_.push_back(static_cast<int>(index));
  max_height_ = std::max(max_height_, o.height);

  b2FixtureDef fixture;
  fixture.userData.pointer = tag;
  CreateShapeFixtures(o.shape, &fixture, body);
  if (o.is_moving()) {
    movers_.emplace_back(body, index);
  }
}

void World::CreateWalls() {
  if (!scenario_.walls) {
    return;
  }
  const double sx = scenario_.arena_size.x();
  const double sy = scenario_.arena_size.y();
  const double t = scenario_.wall_thickness;
  const uint8_t wall_class = *FindClassId("wall");
  // Four boxes just outside the arena, overlapping at the corners.
  const Vector2d centers[4] = {{0.5 * sx, -0.5 * t},
                               {0.5 * sx, sy + 0.5 * t},
                               {-0.5 * t, 0.5 * sy},
                               {sx + 0.5 * t, 0.5 * sy}};
  const Vector2d halves[4] = {{0.5 * sx + t, 0.5 * t},
                              {0.5 * sx + t, 0.5 * t},
                              {0.5 * t, 0.5 * sy + t},
                              {0.5 * t, 0.5 * sy + t}};
  b2BodyDef def;
  def.type = b2_staticBody;
  b2Body* body = world_->CreateBody(&def);
  for (int i = 0; i < 4; ++i) {
    const uintptr_t tag = tags_.size();
    tags_.push_back({wall_class, scenario_.wall_height, false});
    tag_obstacle_.push_back(-1);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(halves[i].x()),
                 static_cast<float>(halves[i].y()), ToB2(centers[i]), 0.0f);
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.userData.pointer = tag;
    body->CreateFixture(&fixture);
  }
  max_height_ = std::max(max_height_, scenario_.wall_height);
}

void World::CreateRobot(const Pose2& start) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = ToB2(start.xy());
  def.angle = static_cast<float>(start.yaw);
  robot_ = world_->CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * scenario_.robot.footprint.x()),
               static_cast<float>(0.5 * scenario_.robot.footprint.y()));
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = 20.0f;  // About a Jackal's 17 kg over its footprint.
  fixture.friction = 0.5f;
  fixture.userData.pointer = 0;
  robot_fixture_ = robot_->CreateFixture(&fixture);
}

void World::MoveObstacles() {
  // Kinematic bodies get the velocity that lands them exactly on their
  // path at the end of the step.
  for (auto& [body, index] : movers_) {
    const Obstacle& o = scenario_.obstacles[index];
    const Vector2d next =
        MotionPosition(o.shape.center(), *o.motion, time_ + dt_);
    const Vector2d now = FromB2(body->GetPosition());
    body->SetLinearVelocity(ToB2((next - now) / dt_));
  }
}

void World::Step(double v_command, double omega_command) {
  const RobotSpec& r = scenario_.robot;
  const double dv =
      std::clamp(v_command - applied_v_, -r.a_max * dt_, r.a_max * dt_);
  const double dw = std::clamp(omega_command - applied_omega_,
                               -r.alpha_max * dt_, r.alpha_max * dt_);
  applied_v_ = std::clamp(applied_v_ + dv, -r.v_max, r.v_max);
  applied_omega_ = std::clamp(applied_omega_ + dw, -r.omega_max, r.omega_max);
  const float yaw = robot_->GetAngle();
  robot_->SetLinearVelocity(
      b2Vec2(static_cast<float>(applied_v_ * std::cos(yaw)),
             static_cast<float>(applied_v_ * std::sin(yaw))));
  robot_->SetAngularVelocity(static_cast<float>(applied_omega_));
  MoveObstacles();
  world_->Step(static_cast<float>(dt_), 8, 3);
  ++steps_;
  time_ = steps_ * dt_;
}

Pose2 World::robot_pose() const {
  const b2Vec2 p = robot_->GetPosition();
  return {p.x, p.y, robot_->GetAngle()};
}

double World::measured_v() const {
  const b2Vec2 v = robot_->GetLinearVelocity();
  const double yaw = robot_->GetAngle();
  return v.x * std::cos(yaw) + v.y * std::sin(yaw);
}

double World::measured_omega() const {
  return robot_->GetAngularVelocity();
}

const BodyTag& World::TagOf(const b2Fixture* fixture) const {
  return tags_[const_cast<b2Fixture*>(fixture)->GetUserData().pointer];
}

namespace {

// Exact distance between the robot's box and one fixture: Box2D's GJK on
// the shapes' cores (no skin), minus a circle's radius.
double CoreDistance(const b2Fixture* robot, const b2Fixture* other) {
  b2DistanceInput input;
  input.proxyA.Set(robot->GetShape(), 0);
  input.proxyB.Set(other->GetShape(), 0);
  input.transformA = robot->GetBody()->GetTransform();
  input.transformB = other->GetBody()->GetTransform();
  input.useRadii = false;
  b2SimplexCache cache;
  cache.count = 0;
  b2DistanceOutput output;
  b2Distance(&output, &cache, &input);
  double d = output.distance;
  if (other->GetShape()->GetType() == b2Shape::e_circle) {
    d -= other->GetShape()->m_radius;
  }
  return std::max(d, 0.0);
}

class CollectFixtures : public b2QueryCallback {
 public:
  explicit CollectFixtures(const b2Fixture* skip) : skip_(skip) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture != skip_) {
      found.push_back(fixture);
    }
    return true;
  }
  std::vector<b2Fixture*> found;

 private:
  const b2Fixture* skip_;
};

}  // namespace

double World::Clearance() const {
  // Grow the search box until it finds a fixture; the nearest one is then
  // within the box's half-width, so the answer is exact.
  const b2AABB& box = robot_fixture_->GetAABB(0);
  const double limit = 2.0 * (scenario_.arena_size.norm() + 10.0);
  for (double margin = 1.0; margin <= limit; margin *= 2.0) {
    b2AABB query;
    const float m = static_cast<float>(margin);
    query.lowerBound = box.lowerBound - b2Vec2(m, m);
    query.upperBound = box.upperBound + b2Vec2(m, m);
    CollectFixtures collect(robot_fixture_);
    world_->QueryAABB(&collect, query);
    double best = std::numeric_limits<double>::infinity();
    for (const b2Fixture* f : collect.found) {
      best = std::min(best, CoreDistance(robot_fixture_, f));
    }
    if (best <= margin) {
      return best;
    }
  }
  return std::numeric_limits<double>::infinity();
}

ObstaclePiece World::ShapeOf(const b2Fixture* fixture) const {
  const uintptr_t tag = const_cast<b2Fixture*>(fixture)->GetUserData().pointer;
  ObstaclePiece piece;
  piece.class_id = tags_[tag].class_id;
  piece.height = tags_[tag].height;
  piece.obstacle = tag_obstacle_[tag];
  const b2Transform& xf = fixture->GetBody()->GetTransform();
  if (fixture->GetShape()->GetType() == b2Shape::e_circle) {
    const auto* circle = static_cast<const b2CircleShape*>(fixture->GetShape());
    piece.shape =
        Shape::MakeCircle(FromB2(b2Mul(xf, circle->m_p)), circle->m_radius);
  } else {
    const auto* polygon =
        static_cast<const b2PolygonShape*>(fixture->GetShape());
    Polygon outline;
    for (int i = 0; i < polygon->m_count; ++i) {
      outline.push_back(FromB2(b2Mul(xf, polygon->m_vertices[i])));
    }
    piece.shape = Shape::MakePolygon(std::move(outline),
                                     FromB2(b2Mul(xf, polygon->m_centroid)));
  }
  return piece;
}

std::vector<ObstaclePiece> World::ObstaclesNear(const Vector2d& center,
                                                double radius) const {
  b2AABB query;
  query.lowerBound = ToB2(center - Vector2d(radius, radius));
  query.upperBound = ToB2(center + Vector2d(radius, radius));
  CollectFixtures collect(robot_fixture_);
  world_->QueryAABB(&collect, query);
  std::vector<ObstaclePiece> out;
  for (const b2Fixture* f : collect.found) {
    ObstaclePiece piece = ShapeOf(f);
    if (piece.shape.DistanceTo(center) <= radius) {
      out.push_back(std::move(piece));
    }
  }
  // Box2D's query order depends on its tree; sort for determinism.
  std::sort(out.begin(), out.end(),
            [](const ObstaclePiece& a, const ObstaclePiece& b) {
              return std::tie(a.obstacle, a.shape.center().x(),
                              a.shape.center().y()) <
                     std::tie(b.obstacle, b.shape.center().x(),
                              b.shape.center().y());
            });
  return out;
}

}  // namespace povbench
