#include "planners/dwa/critics.h"

#include <cmath>
#include <numbers>

#include "planners/dwa/dwa_core.h"

namespace povbench::dwa {

namespace {

class HeadingCritic final : public DwaCritic {
 public:
  using DwaCritic::DwaCritic;

  void Prepare(const CriticContext& context) override { goal_ = context.goal; }

  double Score(const Trajectory& t) const override {
    const motion::FootprintPose& end = t.poses->back();
    const double to_goal = std::atan2(goal_.y() - end.y, goal_.x() - end.x);
    const double error =
        std::remainder(to_goal - end.yaw, 2.0 * std::numbers::pi);
    return 1.0 - std::abs(error) / std::numbers::pi;
  }

 private:
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
};

// The roll-out measured the clearance for its collision test: the critic
// reads it rather than measuring again.
class ClearanceCritic final : public DwaCritic {
 public:
  using DwaCritic::DwaCritic;

  double Score(const Trajectory& t) const override { return t.clearance; }
};

class VelocityCritic final : public DwaCritic {
 public:
  using DwaCritic::DwaCritic;

  void Prepare(const CriticContext& context) override {
    v_max_ = context.v_max;
  }

  double Score(const Trajectory& t) const override {
    return v_max_ > 0.0 ? t.v / v_max_ : 0.0;
  }

 private:
  double v_max_ = 0.0;
};

using Row = DwaCriticRow;

// The one list of the DWA's critics. Its weights' parameters (name, range
// and doc) are declared from here (dwa_params.cc), in this order.
constexpr Row kCritics[] = {
    Row::Of<HeadingCritic>("heading", &DwaConfig::heading_weight,
                           "heading_weight",
                           "alpha: weight of facing the goal at the arc's end"),
    Row::Of<ClearanceCritic>(
        "clearance", &DwaConfig::clearance_weight, "clearance_weight",
        "beta: weight of the distance to obstacles on the arc"),
    Row::Of<VelocityCritic>("velocity", &DwaConfig::velocity_weight,
                            "velocity_weight",
                            "gamma: weight of forward speed"),
};

}  // namespace

std::span<const DwaCriticRow> CriticTable() {
  return kCritics;
}

const std::vector<std::string>& CriticNames() {
  static const std::vector<std::string> names =
      motion::CriticNames(CriticTable());
  return names;
}

}  // namespace povbench::dwa
