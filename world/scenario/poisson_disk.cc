#include "world/scenario/poisson_disk.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/random.h"

namespace povbench {
namespace {

using Eigen::Vector2d;

struct Candidate {
  Vector2d center;
  double bound;  // Bounding radius.
  size_t kind;
};

// A uniform grid of placed obstacles' centres for neighbour queries.
class CenterGrid {
 public:
  CenterGrid(const Vector2d& lo, const Vector2d& hi, double cell)
      : lo_(lo), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
    cells_.resize(static_cast<size_t>(nx_) * ny_);
  }

  void Insert(const Vector2d& p, size_t id) { cells_[Index(p)].push_back(id); }

  template <typename Fn>
  void ForEachNear(const Vector2d& p, double radius, Fn&& fn) const {
    const int x0 = Clamp((p.x() - radius - lo_.x()) / cell_, nx_);
    const int x1 = Clamp((p.x() + radius - lo_.x()) / cell_, nx_);
    const int y0 = Clamp((p.y() - radius - lo_.y()) / cell_, ny_);
    const int y1 = Clamp((p.y() + radius - lo_.y()) / cell_, ny_);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        for (size_t id : cells_[static_cast<size_t>(y) * nx_ + x]) {
          if (!fn(id)) {
            return;
          }
        }
      }
    }
  }

 private:
  static int Clamp(double value, int n) {
    return std::clamp(static_cast<int>(std::floor(value)), 0, n - 1);
  }
  size_t Index(const Vector2d& p) const {
    return static_cast<size_t>(Clamp((p.y() - lo_.y()) / cell_, ny_)) * nx_ +
           Clamp((p.x() - lo_.x()) / cell_, nx_);
  }

  Vector2d lo_;
  double cell_;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<size_t>> cells_;
};

size_t PickKind(const std::vector<GeneratedClass>& classes, Rng& rng) {
  double total = 0.0;
  for (const GeneratedClass& c : classes) {
    total += c.weight;
  }
  double x = rng.Uniform() * total;
  for (size_t i = 0; i < classes.size(); ++i) {
    x -= classes[i].weight;
    if (x < 0.0) {
      return i;
    }
  }
  return classes.size() - 1;
}

double DrawBound(const GeneratedClass& c, Rng& rng, double* side_a,
                 double* side_b) {
  if (c.shape == GeneratedShape::kCircle) {
    return rng.Uniform(c.radius.x(), std::nextafter(c.radius.y(), INFINITY));
  }
  *side_a =
      rng.Uniform(c.box_side.x(), std::nextafter(c.box_side.y(), INFINITY));
  *side_b =
      rng.Uniform(c.box_side.x(), std::nextafter(c.box_side.y(), INFINITY));
  return 0.5 * std::hypot(*side_a, *side_b);
}

// One drawn obstacle before its place: its class and bounding radius (and
// box sides).
struct Draw {
  size_t kind = 0;
  double bound = 0.0;
  double side_a = 0.0;
  double side_b = 0.0;
};

// One run of the generator: the random stream, the placed obstacles and
// their grid. The stream's draws come in a fixed order (kind, size, then
// place; heights and yaws last), which the scenarios' layouts depend on.
class Packer {
 public:
  Packer(const PoissonDiskSpec& spec, const std::vector<Obstacle>& existing)
      : spec_(spec),
        rng_(DeriveSeed(spec.seed, {HashString("poisson_disk")})),
        gap_(spec.min_gap),
        max_bound_(MaxBound(spec)),
        grid_(spec.region_min, spec.region_max,
              std::max(2.0 * max_bound_ + gap_, 0.1)) {
    // Existing obstacles that reach into the region constrain the packing.
    for (const Obstacle& o : existing) {
      if (!o.is_moving()) {
        fixed_.push_back(&o);
      }
    }
  }

  // Seeds the front at a random spot that fits.
  void SeedFront() {
    for (int tries = 0; tries < 1000 && placed_.empty(); ++tries) {
      const Draw d = DrawOne();
      if (TryPlace(RandomInRegion(), d)) {
        active_.push_back(0);
      }
    }
  }

  // Bridson's front: candidates in the annulus [gap, 2 gap] beyond a
  // random active obstacle's edge; one that finds no place leaves it.
  void GrowFront() {
    while (!active_.empty() && !Full()) {
      const size_t slot = static_cast<size_t>(
          rng_.UniformInt(static_cast<int>(active_.size())));
      const Candidate parent = placed_[active_[slot]];
      bool found = false;
      for (int k = 0; k < spec_.attempts && !found; ++k) {
        const Draw d = DrawOne();
        const double r = parent.bound + d.bound + gap_ * (1.0 + rng_.Uniform());
        const double angle = 2.0 * std::numbers::pi * rng_.Uniform();
        const Vector2d p =
            parent.center + r * Vector2d(std::cos(angle), std::sin(angle));
        if (TryPlace(p, d)) {
          active_.push_back(placed_.size() - 1);
          found = true;
        }
      }
      if (!found) {
        active_[slot] = active_.back();
        active_.pop_back();
      }
    }
  }

  // Random darts fill what the front missed.
  void ThrowDarts() {
    for (int dart = 0; dart < spec_.fill_darts && !Full(); ++dart) {
      const Draw d = DrawOne();
      TryPlace(RandomInRegion(), d);
    }
  }

  std::vector<Obstacle> MakeObstacles() {
    std::vector<Obstacle> out;
    out.reserve(placed_.size());
    for (size_t i = 0; i < placed_.size(); ++i) {
      const GeneratedClass& c = spec_.classes[placed_[i].kind];
      Obstacle o;
      o.class_id = c.class_id;
      // The height is drawn before the yaw: keep the order of the draws.
      o.height =
          rng_.Uniform(c.height.x(), std::nextafter(c.height.y(), INFINITY));
      if (c.shape == GeneratedShape::kCircle) {
        o.shape = Shape::MakeCircle(placed_[i].center, placed_[i].bound);
      } else {
        const double yaw = rng_.Uniform(-std::numbers::pi, std::numbers::pi);
        o.shape = Shape::MakeBox(placed_[i].center,
                                 Vector2d(sides_a_[i], sides_b_[i]), yaw);
      }
      out.push_back(std::move(o));
    }
    return out;
  }

 private:
  static double MaxBound(const PoissonDiskSpec& spec) {
    double max_bound = 0.0;
    for (const GeneratedClass& c : spec.classes) {
      max_bound =
          std::max(max_bound, c.shape == GeneratedShape::kCircle
                                  ? c.radius.y()
                                  : 0.5 * std::sqrt(2.0) * c.box_side.y());
    }
    return max_bound;
  }

  bool Full() const {
    return placed_.size() >= static_cast<size_t>(spec_.max_count);
  }

  Draw DrawOne() {
    Draw d;
    d.kind = PickKind(spec_.classes, rng_);
    d.bound = DrawBound(spec_.classes[d.kind], rng_, &d.side_a, &d.side_b);
    return d;
  }

  // Kept as one constructor call, as it always was: the order in which a
  // compiler evaluates the two draws is its own, and the layouts depend on
  // it.
  Vector2d RandomInRegion() {
    return Vector2d(rng_.Uniform(spec_.region_min.x(), spec_.region_max.x()),
                    rng_.Uniform(spec_.region_min.y(), spec_.region_max.y()));
  }

  bool Fits(const Vector2d& p, double bound) const {
    if (p.x() - bound < spec_.region_min.x() ||
        p.x() + bound > spec_.region_max.x() ||
        p.y() - bound < spec_.region_min.y() ||
        p.y() + bound > spec_.region_max.y()) {
      return false;
    }
    for (const Obstacle* o : fixed_) {
      if (o->shape.DistanceTo(p) - bound < gap_) {
        return false;
      }
    }
    bool ok = true;
    grid_.ForEachNear(p, bound + max_bound_ + gap_, [&](size_t id) {
      const Candidate& q = placed_[id];
      if ((q.center - p).norm() - q.bound - bound < gap_) {
        ok = false;
      }
      return ok;
    });
    return ok;
  }

  // Places the drawn obstacle at p if it fits there.
  bool TryPlace(const Vector2d& p, const Draw& d) {
    if (!Fits(p, d.bound)) {
      return false;
    }
    grid_.Insert(p, placed_.size());
    placed_.push_back({p, d.bound, d.kind});
    sides_a_.push_back(d.side_a);
    sides_b_.push_back(d.side_b);
    return true;
  }

  const PoissonDiskSpec& spec_;
  Rng rng_;
  double gap_;
  double max_bound_;
  CenterGrid grid_;
  std::vector<const Obstacle*> fixed_;
  std::vector<Candidate> placed_;
  std::vector<double> sides_a_, sides_b_;
  std::vector<size_t> active_;
};

}  // namespace

std::vector<Obstacle> GeneratePoissonDisk(
    const PoissonDiskSpec& spec, const std::vector<Obstacle>& existing) {
  Packer packer(spec, existing);
  packer.SeedFront();
  packer.GrowFront();
  packer.ThrowDarts();
  return packer.MakeObstacles();
}

}  // namespace povbench
