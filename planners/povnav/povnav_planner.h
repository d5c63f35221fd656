#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "planners/api/planner.h"
#include "planners/motion/point_memory.h"
#include "planners/povnav/free_space.h"
#include "planners/povnav/hog.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/planning_frame.h"
#include "planners/povnav/pog.h"
#include "planners/povnav/povnav_config.h"
#include "planners/povnav/safety_governor.h"
#include "planners/povnav/servo.h"
#include "planners/vision/mask_filter.h"

namespace povbench {

// POVNav (Pushp et al., ISER 2023) as the paper defines it, stage by stage
// (planners/povnav/*.h); see planners/povnav/README.md for the parameters
// and the choices made where the paper is vague.
//
// Variants (parameter `variant`, PovNavVariant) for ablations.
class PovNavPlanner : public Planner {
 public:
  using Config = PovNavConfig;
  using Variant = PovNavVariant;
  // What the last tick did.
  enum class Mode { kStopped, kServo, kTurnToGoal, kBlocked };

  // Throws ParamError when `config` does not validate.
  PovNavPlanner(const Config& config, const PlannerContext& context);
  static std::vector<VariantSpec> DefaultVariants();
  // The planner of `config`'s variant: the authors' code's algorithm
  // (AuthorsPovNavPlanner) for `authors`, else this one. Throws ParamError
  // when `config` does not validate.
  static std::unique_ptr<Planner> Create(const Config& config,
                                         const PlannerContext& context);

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  // The paper's pipeline; Act() passes its command through the governor.
  Action Decide(const Observation& observation, PlannerTrace* trace);
  // Stages 1, 2 and 6a: the horizon, the POG and lambda, traced.
  povnav::Pog SeeHorizon(const Observation& o, double theta,
                         PlannerTrace* trace, double* lambda);
  // A goal behind (POG on the bottom border) turns the robot in place.
  bool TurnsToGoal(const povnav::Pog& pog, double theta) const;
  Action TurnToGoal(double theta, PlannerTrace* trace);
  // Stages 3-4: the HOG among the horizon pixels, or nullopt.
  std::optional<povnav::HorizonPixel> ChooseHog(const povnav::Pog& pog,
                                                const Observation& o,
                                                PlannerTrace* trace);
  // Stages 5-7: the visual path to the HOG, phi and the servo.
  Action FollowHog(const povnav::HorizonPixel& hog, double lambda, double theta,
                   const Observation& o, PlannerTrace* trace);
  Action Servo(double lambda, double phi, const Eigen::Vector2d& aim,
               const Observation& o);
  Action Blocked(double theta, PlannerTrace* trace);
  std::optional<Eigen::Vector2d> PredictPreviousHog(const Observation& o) const;
  // The HOG candidates (indices into *pixels) of the variant, with the
  // Pareto set over the footprint-feasible pixels (feasible_pareto).
  std::vector<size_t> FeasibleCandidates(
      double goal_angle, const std::optional<Eigen::Vector2d>& previous,
      std::vector<povnav::HorizonPixel>* pixels) const;
  // The HOG of the variant's reading (an index into *pixels), with the
  // Pareto set it came from in *shown; nullopt when there is none.
  std::optional<size_t> SelectByReading(
      const povnav::Pog& pog, const std::optional<Eigen::Vector2d>& previous,
      std::vector<povnav::HorizonPixel>* pixels,
      std::vector<size_t>* shown) const;
  // The paper's reading: eq. 5 over the whole horizon's Pareto set (Remark
  // 1), whatever the footprint can reach.
  std::optional<size_t> ParetoHog(
      const povnav::Pog& pog, const std::optional<Eigen::Vector2d>& previous,
      std::vector<povnav::HorizonPixel>* pixels,
      std::vector<size_t>* pareto) const;
  // The reading reachable_member: the Pareto set of the whole horizon,
  // then the best-scoring member (eq. 5) that the footprint can reach.
  std::optional<size_t> ParetoThenReachable(
      const povnav::Pog& pog, const std::optional<Eigen::Vector2d>& previous,
      std::vector<povnav::HorizonPixel>* pixels,
      std::vector<size_t>* pareto) const;
  bool Feasible(const povnav::HorizonPixel& px,
                const std::optional<Eigen::Vector2d>& previous) const;
  // The goal's pixel (on the bottom row when the goal is in the blind zone
  // below the image) when a body-wide corridor to it lies on navigable
  // ground (goal_corridor.h), within final_approach.
  struct GoalSighting {
    int u = 0;
    int v = 0;
    bool blind = false;  // Below the image: the pixel only stands in for it.
  };
  std::optional<GoalSighting> GoalInView(const Observation& o) const;
  Action FinalApproach(const GoalSighting& goal, double theta,
                       const Observation& o, PlannerTrace* trace);
  bool FarEnough(const Eigen::Vector2d& p,
                 const std::optional<Eigen::Vector2d>& previous) const;
  Action Governed(const Action& desired, const Observation& o,
                  PlannerTrace* trace);

  // A candidate within this fraction of the diagonal of the predicted
  // previous HOG counts as the same sub-goal.
  static constexpr double kTrackRadius = 0.05;
  // Horizon points farther than this cannot be reached within the
  // governor's horizon.
  static constexpr double kGovernorRange = 4.0;
  // Remembered points farther than this are behind the robot's concerns:
  // it turns past what is beside it.
  static constexpr double kMemoryRange = 2.0;

  PlannerContext context_;
  Config config_;
  povnav::HogWeights weights_;
  povnav::PlanningFrame frame_;
  povnav::RowClearance clearance_;
  double turn_rate_;
  MaskFilter mask_filter_;
  povnav::GovernorConfig governor_;
  motion::PointMemory memory_;
  povnav::VisualServo servo_;
  double min_hog_distance_;  // px: min_subgoal as a pixel distance.
  double lambda_stop_px_;
  double lambda_free_px_;      // px: lambda0, the proximity of full speed.
  int lookahead_row_;          // The row of the ground `lookahead` ahead.
  double blocked_side_ = 0.0;  // +1 left, -1 right while turning blocked.
  Mode mode_ = Mode::kStopped;
  std::optional<Eigen::Vector2d> previous_hog_;  // Ground point in B.
  // Scratch, reused across ticks.
  std::vector<int> psi_;
  povnav::FreeSpace free_;
};

}  // namespace povbench
