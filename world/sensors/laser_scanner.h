#pragma once

#include "common/random.h"
#include "world/sensors/laser_scan.h"
#include "world/sim/world.h"

namespace povbench {

// The ray-cast 2-D laser: every beam returns the distance to the first
// obstacle or wall (taller than the mount) it meets in the horizontal plane.
//
// How: instead of one Box2D ray cast per beam, the obstacles within range
// come from one broad-phase query, and each is swept across the few beams
// its angular extent covers (a circle by its tangent angles, a polygon edge
// by its end points), keeping each beam's nearest hit. A scan costs about
// the number of nearby obstacles plus the beams they cover.
class LaserScanner {
 public:
  explicit LaserScanner(const LaserSpec& spec);

  // The scan from the robot's pose in `world`; noise and dropouts (when the
  // spec has them) draw from `rng`, beam by beam in order, noise before
  // dropout. Not thread-safe: each thread uses its own scanner.
  void Scan(const World& world, Rng* rng, LaserScan* scan);

  const LaserSpec& spec() const { return spec_; }

 private:
  // Keep each covered beam's nearest hit on a circle or segment given in
  // the sensor frame.
  void HitCircle(double cx, double cy, double r);
  void HitSegment(double ax, double ay, double bx, double by);
  // Calls f(k) for the beams whose bearing lies in [lo, hi] (sensor
  // frame, lo <= hi, a span shorter than 2 pi), the span also tried 2 pi
  // up and down so that it may cross the back of the scanner.
  template <typename F>
  void ForBeamsBetween(double lo, double hi, F&& f);

  LaserSpec spec_;
  std::vector<double> cos_, sin_;
  std::vector<float> ranges_;  // Nearest hit per beam, m (inf = none).
};

}  // namespace povbench
