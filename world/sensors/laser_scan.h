#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace povbench {

// What a scenario says of the 2-D laser scanner (docs/formats.md, laser).
// The defaults are the Clearpath Jackal's front laser as the BARN challenge
// simulates it (a SICK LMS1xx-class scanner): 270 degrees in 720 beams,
// mounted ahead of the body origin above the ground. Box2D-free, so that
// planners may include it.
struct LaserSpec {
  double fov_deg = 270.0;       // Centred on the body's x axis.
  int beams = 720;              // Spread evenly from -fov/2 to +fov/2.
  double range_min = 0.1;       // m: nearer returns read as no return.
  double range_max = 30.0;      // m: farther returns read as no return.
  double mount_forward = 0.12;  // m ahead of the body origin.
  double mount_height = 0.2;    // m: obstacles this low are not seen.
  // From the episode's random stream: Gaussian range noise (sigma, m) and
  // the probability that a beam reads nothing (NaN).
  double range_noise = 0.0;
  double dropout = 0.0;

  double angle_min() const { return -0.5 * fov_deg * std::numbers::pi / 180; }
  double angle_increment() const {
    return beams > 1 ? fov_deg * std::numbers::pi / 180 / (beams - 1) : 0.0;
  }
  // Beam k's bearing in the body frame, rad.
  double angle(int k) const { return angle_min() + k * angle_increment(); }
};

// One scan, ranges from the sensor's origin (mount_forward, 0) in the body
// frame along beam k's bearing: a distance in [range_min, range_max], +inf
// for no return within range, NaN for a dropout.
struct LaserScan {
  LaserSpec spec;
  std::vector<float> ranges;
};

}  // namespace povbench
