#pragma once

#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "planners/api/config_table.h"
#include "planners/api/params.h"
#include "planners/motion/footprint_distance.h"

namespace povbench::motion {

// Trajectory critics in the style of Nav2's DWB (dwb_core's
// TrajectoryCritic), the one interface of the DWA planners' critics
// (planners/dwa/critics.h) and nav-stack's (planners/navstack/
// costmap_critics.h). A critic is made once with its name and scale (its
// weight), prepared once per decision with what all of that decision's
// critics read (`Context`: each planner family has its own, so a critic
// can only be given to planners that supply what it reads), then asked to
// score every candidate. A score is the critic's raw value; each planner
// combines the values and scales in its own way (the DWA: each value over
// its sum across the admissible candidates, weighted, greatest wins;
// nav-stack: the weighted sum, least wins). A negative score means the
// candidate is invalid: the planner rejects it whatever the others say.

// One candidate: the command held for the roll-out and the poses it
// sweeps, in the planner's frame.
struct Trajectory {
  double v = 0.0;                                     // m/s
  double omega = 0.0;                                 // rad/s
  const std::vector<FootprintPose>* poses = nullptr;  // Never empty.
  // m, the least clearance along the poses as the DWA's roll-out measured
  // it against its obstacle field (its collision test needs it anyway);
  // 0 for planners that measure none.
  double clearance = 0.0;
};

template <class Context>
class TrajectoryCritic {
 public:
  TrajectoryCritic(std::string name, double scale)
      : name_(std::move(name)), scale_(scale) {}
  virtual ~TrajectoryCritic() = default;
  TrajectoryCritic(const TrajectoryCritic&) = delete;
  TrajectoryCritic& operator=(const TrajectoryCritic&) = delete;

  // Once per decision, before its first Score. What `context` points to
  // may not outlive the call; a critic keeps what it needs.
  virtual void Prepare(const Context& context) { static_cast<void>(context); }
  // One candidate's raw value; negative: the candidate is invalid.
  virtual double Score(const Trajectory& trajectory) const = 0;

  const std::string& name() const { return name_; }
  double scale() const { return scale_; }

 private:
  std::string name_;
  double scale_;
};

// How a PoseCritic folds its poses' scores into the trajectory's, from 0.
enum class PoseFold {
  kLast,  // The last pose's score.
  kMax,   // The greatest.
};

// A critic that scores a trajectory pose by pose, as DWB's obstacle and
// map-grid critics do: ScorePose at each pose in order, folded; the first
// negative pose score is the trajectory's (it is invalid there). A planner
// that ends a roll-out at the first pose any of its critics refuses
// (base_local_planner's generateTrajectory) calls ScorePose and Fold itself
// as it rolls out, instead of Score.
template <class Context>
class PoseCritic : public TrajectoryCritic<Context> {
 public:
  PoseCritic(std::string name, double scale, PoseFold fold)
      : TrajectoryCritic<Context>(std::move(name), scale), fold_(fold) {}

  // One pose's score; negative: the trajectory is invalid at this pose.
  virtual double ScorePose(const FootprintPose& pose) const = 0;

  // The score so far (0 before the first pose) with the next pose's.
  double Fold(double so_far, double pose_score) const {
    return fold_ == PoseFold::kMax ? std::max(so_far, pose_score) : pose_score;
  }

  double Score(const Trajectory& trajectory) const final {
    double score = 0.0;
    for (const FootprintPose& pose : *trajectory.poses) {
      const double s = ScorePose(pose);
      if (s < 0.0) {
        return s;
      }
      score = Fold(score, s);
    }
    return score;
  }

 private:
  PoseFold fold_;
};

// A row of a planner family's table of critics, the one list of them: the
// critic's name, its factory, the member of the planner's config that
// holds its weight, and that weight's parameter (name and doc), which
// DeclareWeights declares from the row.
template <class Config, class Critic>
struct CriticRow {
  using Factory = std::unique_ptr<Critic> (*)(std::string name, double scale,
                                              const Config& config);

  const char* name;
  Factory make;
  double Config::*weight;
  const char* weight_parameter;
  const char* weight_doc;

  // The row of critic T, made as T(name, scale) or, when T reads more of
  // the config, T(name, scale, config).
  template <class T>
  static constexpr CriticRow Of(const char* name, double Config::*weight,
                                const char* weight_parameter,
                                const char* weight_doc) {
    return {name, &Make<T>, weight, weight_parameter, weight_doc};
  }

  template <class T>
  static std::unique_ptr<Critic> Make(std::string name, double scale,
                                      const Config& config) {
    if constexpr (std::is_constructible_v<T, std::string, double,
                                          const Config&>) {
      return std::make_unique<T>(std::move(name), scale, config);
    } else {
      return std::make_unique<T>(std::move(name), scale);
    }
  }
};

template <class Config, class Critic>
using CriticTable = std::span<const CriticRow<Config, Critic>>;

// The rows' names, in the table's order.
template <class Config, class Critic>
std::vector<std::string> CriticNames(CriticTable<Config, Critic> table) {
  std::vector<std::string> names;
  for (const CriticRow<Config, Critic>& row : table) {
    names.emplace_back(row.name);
  }
  return names;
}

// The critics `names` chooses out of `table`, in that order, each scaled by
// its weight in `config`. Throws ParamError(parameter, ...) naming the
// first unknown critic and the known ones.
template <class Config, class Critic>
std::vector<std::unique_ptr<Critic>> MakeCritics(
    CriticTable<Config, Critic> table, const std::vector<std::string>& names,
    const Config& config, const std::string& parameter) {
  std::vector<std::unique_ptr<Critic>> critics;
  for (const std::string& name : names) {
    const auto row =
        std::find_if(table.begin(), table.end(),
                     [&](const auto& r) { return name == r.name; });
    if (row == table.end()) {
      std::string known;
      for (const std::string& n : CriticNames(table)) {
        known += (known.empty() ? "" : ", ") + n;
      }
      throw ParamError(
          parameter, "unknown critic \"" + name + "\" (known: " + known + ")");
    }
    critics.push_back(row->make(name, config.*(row->weight), config));
  }
  return critics;
}

// Every critic of `table`, in its order, each scaled by its weight.
template <class Config, class Critic>
std::vector<std::unique_ptr<Critic>> MakeAllCritics(
    CriticTable<Config, Critic> table, const Config& config) {
  std::vector<std::unique_ptr<Critic>> critics;
  for (const CriticRow<Config, Critic>& row : table) {
    critics.push_back(row.make(row.name, config.*(row.weight), config));
  }
  return critics;
}

// Declares each row's weight parameter in `fields` (0 to 100), in the
// rows' order.
template <class Config, class Critic>
void DeclareWeights(CriticTable<Config, Critic> table,
                    ConfigTable<Config>* fields) {
  for (const CriticRow<Config, Critic>& row : table) {
    fields->Number(row.weight_parameter, row.weight, 0.0, 100.0,
                   row.weight_doc);
  }
}

}  // namespace povbench::motion
