#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "planners/api/config_table.h"
#include "planners/api/planner.h"
#include "planners/navstack/costmap.h"
#include "planners/navstack/global_planner.h"
#include "planners/navstack/local_planner.h"

namespace povbench {

// nav-stack's parameters: move_base's, its costmaps' and base_local_
// planner's, with BARN's configuration as defaults (README.md beside this
// file says which are BARN's and which move_base's own defaults).
struct NavStackConfig {
  navstack::CostmapSpec costmap;
  double footprint_length = 0.42;  // m, BARN's costmap footprint
  double footprint_width = 0.33;
  double footprint_padding = 0.1;  // m on every side
  double local_size = 10.0;        // m, the rolling local costmap's side
  double global_size = 40.0;       // m, the global costmap's side
  navstack::LocalPlannerSpec local;
  double planner_frequency = 2.0;     // Hz: replanning while the map changes
  double planner_patience = 5.0;      // s without a plan before recovery
  double controller_patience = 15.0;  // s without a command before recovery
  double oscillation_timeout = 10.0;  // s without oscillation_distance moved
  double oscillation_distance = 0.5;  // m
  double conservative_reset_distance = 3.0;  // m
  double rotate_speed = 1.0;                 // rad/s of the rotate recovery

  static const ConfigTable<NavStackConfig>& Table();
  void Validate() const { Table().Check(*this); }
};

// A move_base-like navigation stack on the laser (planners/navstack/
// README.md): global and rolling local costmaps built from the scans only,
// a global A* plan replanned as the map changes, base_local_planner's DWA
// following it, and move_base's recoveries (clear the costmap beyond a
// distance, rotate in place; conservative, then aggressive; then abort).
class NavStackPlanner : public Planner {
 public:
  using Config = NavStackConfig;

  NavStackPlanner(const Config& config, const PlannerContext& context);
  static std::vector<VariantSpec> DefaultVariants();

  PlannerNeeds needs() const override;
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  enum class State { kPlanning, kControlling, kRecovering, kAborted };

  void Sense(const Observation& o);
  void Replan(const Observation& o);
  Action Control(const Observation& o);
  // Starts the next recovery, or aborts when none is left.
  void StartRecovery(double time, const char* why);
  Action Recover(const Observation& o);
  void Trace(const Observation& o, PlannerTrace* trace) const;

  Config config_;
  PlannerContext context_;
  std::unique_ptr<navstack::Costmap> global_, local_;
  navstack::GlobalPlanner global_planner_;
  navstack::LocalPlanner local_planner_;
  State state_ = State::kPlanning;
  Pose2 pose_;
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();  // odom frame
  std::vector<Eigen::Vector2d> plan_;
  bool map_changed_ = true;
  double last_plan_time_ = -1e9;
  double last_valid_plan_ = 0.0;
  double last_valid_control_ = 0.0;
  Eigen::Vector2d oscillation_pose_ = Eigen::Vector2d::Zero();
  double oscillation_time_ = 0.0;
  int recovery_index_ = 0;
  double rotated_ = 0.0;  // rad turned in the current rotate recovery
  double last_yaw_ = 0.0;
  std::string last_mode_;
  std::string recovery_reason_;
  int replans_ = 0;
};

}  // namespace povbench
