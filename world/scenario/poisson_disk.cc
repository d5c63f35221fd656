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
  if (c.shape == ShapeKind::kCircle) {
    return rng.Uniform(c.radius.x(), std::nextafter(c.radius.y(), INFINITY));
  }
  *side_a =
      rng.Uniform(c.box_side.x(), std::nextafter(c.box_side.y(), INFINITY));
  *side_b =
      rng.Uniform(c.box_side.x(), std::nextafter(c.box_side.y(), INFINITY));
  return 0.5 * std::hypot(*side_a, *side_b);
}

}  // namespace

std::vector<Obstacle> GeneratePoissonDisk(
    const PoissonDiskSpec& spec, const std::vector<Obstacle>& existing) {
  Rng rng(DeriveSeed(spec.seed, {HashString("poisson_disk")}));
  const double gap = spec.min_gap;

  double max_bound = 0.0;
  for (const GeneratedClass& c : spec.classes) {
    max_bound =
        std::max(max_bound, c.shape == ShapeKind::kCircle
                                ? c.radius.y()
                                : 0.5 * std::sqrt(2.0) * c.box_side.y());
  }
  std::vector<Candidate> placed;
  CenterGrid grid(spec.region_min, spec.region_max,
                  std::max(2.0 * max_bound + gap, 0.1));

  // Existing obstacles that reach into the region constrain the packing.
  std::vector<const Obstacle*> fixed;
  for (const Obstacle& o : existing) {
    if (!o.is_moving()) {
      fixed.push_back(&o);
    }
  }

  auto fits = [&](const Vector2d& p, double bound) {
    if (p.x() - bound < spec.region_min.x() ||
        p.x() + bound > spec.region_max.x() ||
        p.y() - bound < spec.region_min.y() ||
        p.y() + bound > spec.region_max.y()) {
      return false;
    }
    for (const Obstacle* o : fixed) {
      if (o->DistanceTo(p) - bound < gap) {
        return false;
      }
    }
    bool ok = true;
    grid.ForEachNear(p, bound + max_bound + gap, [&](size_t id) {
      const Candidate& q = placed[id];
      if ((q.center - p).norm() - q.bound - bound < gap) {
        ok = false;
      }
      return ok;
    });
    return ok;
  };

  std::vector<Obstacle> out;
  std::vector<double> sides_a, sides_b;
  auto place = [&](const Vector2d& p, double bound, size_t kind, double a,
                   double b) {
    grid.Insert(p, placed.size());
    placed.push_back({p, bound, kind});
    sides_a.push_back(a);
    sides_b.push_back(b);
  };

  // Seed the front at a random spot that fits.
  std::vector<size_t> active;
  for (int tries = 0; tries < 1000 && placed.empty(); ++tries) {
    const size_t kind = PickKind(spec.classes, rng);
    double a = 0.0, b = 0.0;
    const double bound = DrawBound(spec.classes[kind], rng, &a, &b);
    const Vector2d p(rng.Uniform(spec.region_min.x(), spec.region_max.x()),
                     rng.Uniform(spec.region_min.y(), spec.region_max.y()));
    if (fits(p, bound)) {
      place(p, bound, kind, a, b);
      active.push_back(0);
    }
  }

  while (!active.empty() &&
         placed.size() < static_cast<size_t>(spec.max_count)) {
    const size_t slot =
        static_cast<size_t>(rng.UniformInt(static_cast<int>(active.size())));
    const Candidate parent = placed[active[slot]];
    bool found = false;
    for (int k = 0; k < spec.attempts; ++k) {
      const size_t kind = PickKind(spec.classes, rng);
      double a = 0.0, b = 0.0;
      const double bound = DrawBound(spec.classes[kind], rng, &a, &b);
      const double r = parent.bound + bound + gap * (1.0 + rng.Uniform());
      const double angle = 2.0 * std::numbers::pi * rng.Uniform();
      const Vector2d p =
          parent.center + r * Vector2d(std::cos(angle), std::sin(angle));
      if (fits(p, bound)) {
        place(p, bound, kind, a, b);
        active.push_back(placed.size() - 1);
        found = true;
        break;
      }
    }
    if (!found) {
      active[slot] = active.back();
      active.pop_back();
    }
  }

  for (int dart = 0; dart < spec.fill_darts &&
                     placed.size() < static_cast<size_t>(spec.max_count);
       ++dart) {
    const size_t kind = PickKind(spec.classes, rng);
    double a = 0.0, b = 0.0;
    const double bound = DrawBound(spec.classes[kind], rng, &a, &b);
    const Vector2d p(rng.Uniform(spec.region_min.x(), spec.region_max.x()),
                     rng.Uniform(spec.region_min.y(), spec.region_max.y()));
    if (fits(p, bound)) {
      place(p, bound, kind, a, b);
    }
  }

  out.reserve(placed.size());
  for (size_t i = 0; i < placed.size(); ++i) {
    const GeneratedClass& c = spec.classes[placed[i].kind];
    Obstacle o;
    o.shape = c.shape;
    o.center = placed[i].center;
    o.class_id = c.class_id;
    o.height =
        rng.Uniform(c.height.x(), std::nextafter(c.height.y(), INFINITY));
    if (c.shape == ShapeKind::kCircle) {
      o.radius = placed[i].bound;
    } else {
      o.size = Vector2d(sides_a[i], sides_b[i]);
      o.yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
      o.outline = BoxCorners(o.center, o.size, o.yaw);
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace povbench
