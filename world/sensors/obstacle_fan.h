#pragma once

#include <cstdint>
#include <vector>

#include "world/sim/world.h"

class b2Fixture;

namespace povbench {

// An obstacle along a fan ray, as the range of pixel slopes (height change
// per horizontal metre) whose 3-D rays it stops: slopes in [lowest, side]
// hit its side at `enter`; slopes in (side, highest] come down onto its
// top. Rays below `lowest` meet the ground first.
struct FanInterval {
  float enter;  // Horizontal distance from the camera, m.
  float height;
  float lowest;
  float side;
  float highest;
  uint8_t class_id;
};

// The camera's fan of 2-D rays from the camera centre, one per azimuth
// bin, each with every obstacle interval [enter, exit] along it, nearest
// first. A ray stops behind an obstacle taller than every pixel ray of its
// bin at that distance (`max_slope`), since nothing behind it can be seen.
//
// How: rather than Box2D's tree query per ray (most of the old frame
// time), each frame bins the obstacle fixtures by the fan rays their
// bounding circles can cross, nearest first, and asks each fixture's own
// Box2D ray cast, with the same input Box2D's world query gives it; the
// fractions, hence the intervals, are the ones the world query produced.
class ObstacleFan {
 public:
  ObstacleFan() = default;
  // Ray k points at `azimuth[k]` (rad, from the robot's heading, evenly
  // spaced); `max_slope[k]` is the steepest pixel ray of its bin.
  ObstacleFan(std::vector<double> azimuth, std::vector<float> max_slope,
              double mount_forward, double mount_height);

  void Cast(const World& world);

  int rays() const { return static_cast<int>(azimuth_.size()); }
  // Ray k's intervals are intervals()[begin(k)] .. intervals()[begin(k + 1)).
  uint32_t begin(int k) const { return ray_begin_[k]; }
  const std::vector<FanInterval>& intervals() const { return intervals_; }

 private:
  // A fixture that the fan may cross, with the rays its bounding circle
  // spans and its nearest possible distance from the camera.
  struct Candidate {
    const b2Fixture* fixture;
    const BodyTag* tag;
    float near;  // m, a lower bound of any hit's distance.
    int first_ray;
    int last_ray;
  };
  struct Hit {
    float enter;
    float exit;
    const b2Fixture* fixture;
  };

  void CollectCandidates(const World& world, double cx, double cy, double yaw);
  void BinCandidates();
  void CastRay(const World& world, int k, double cx, double cy, double yaw,
               float range);
  void AppendIntervals(const World& world);

  std::vector<double> azimuth_;
  std::vector<float> max_slope_;
  double mount_forward_ = 0.0;
  float camera_height_ = 0.0f;
  // Per frame (kept to reuse their memory).
  std::vector<Candidate> candidates_;
  std::vector<uint32_t> bin_begin_;  // Per ray, into binned_; rays + 1.
  std::vector<uint32_t> binned_;     // Candidate indices, nearest first.
  std::vector<uint32_t> bin_next_;   // Scratch while filling binned_.
  std::vector<Hit> hits_;
  std::vector<uint32_t> ray_begin_;  // Per ray, into intervals_; rays + 1.
  std::vector<FanInterval> intervals_;
};

}  // namespace povbench
