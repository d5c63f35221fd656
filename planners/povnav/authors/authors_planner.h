#pragma once

#include <optional>
#include <vector>

#include "planners/api/planner.h"
#include "planners/povnav/authors/authors_config.h"
#include "planners/povnav/authors/authors_hog.h"
#include "planners/povnav/authors/authors_path.h"
#include "planners/povnav/authors/authors_servo.h"

namespace povbench {

// `povnav-authors`: the algorithm of the POVNav authors' public ROS code at
// its published defaults (README.md in this folder), beside the paper's
// planner (PovNavPlanner): the HOG as an argmin over the raw mask, the
// code's stepped path, and three PD loops. Needs the mask only.
class AuthorsPovNavPlanner : public Planner {
 public:
  using Config = AuthorsConfig;

  // Throws ParamError when `config` does not validate.
  AuthorsPovNavPlanner(const Config& config, const PlannerContext& context);

  PlannerNeeds needs() const override;
  // Throws std::invalid_argument when the mask is empty or not CV_8U.
  Action Act(const Observation& observation, PlannerTrace* trace) override;

 private:
  // The guide node's phi (rad, positive left) for the goal bearing
  // `theta`, or nullopt when the mask has no HOG candidate.
  std::optional<double> Guide(const cv::Mat& mask, double theta,
                              PlannerTrace* trace) const;

  Config config_;
  povnav::authors::HogParams hog_;
  povnav::authors::PathParams path_;
  povnav::authors::AuthorsServo servo_;
  std::vector<int> psi_;  // Scratch of lambda, reused across ticks.
};

}  // namespace povbench
