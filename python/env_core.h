#pragma once

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "engine/episode_stepper.h"
#include "engine/prepared_scenario.h"
#include "python/loaded_suite.h"

namespace povbench {

// The environment behind povbench.Env: one scenario of a suite (a bare
// scenario file is a suite of one) with its pairs drawn as a run draws
// them, and an episode stepped by the caller's actions through the
// engine's own EpisodeStepper, so that an episode driven with a planner's
// actions ends exactly as the harness's run of it.
class EnvCore {
 public:
  // Throws InputError (the file, or no such scenario).
  EnvCore(const LoadedSuite& suite, const std::string& scenario,
          const PlannerNeeds& sensors);
  // Another environment on the same prepared scenario (pairs are costly to
  // draw), with no episode started.
  EnvCore(const EnvCore& other);

  int pair_count() const { return static_cast<int>(prepared_->pairs.size()); }
  const PreparedScenario& prepared() const { return *prepared_; }

  // A new episode on pair `pair` (an index into the drawn pairs). With no
  // `seed` its random stream is the harness's for that pair; a seed mixes
  // into it for another draw of the noise.
  void Reset(int pair, std::optional<uint64_t> seed);
  // The action of this tick, then physics until the next tick or the end.
  // An action the harness would refuse ends the episode as planner_error.
  void Step(const Action& action);

  bool started() const { return stepper_ != nullptr; }
  const EpisodeStepper& episode() const;
  EpisodeResult Result() const { return episode().Result(); }

  // RGB images: the map with the path driven so far; the planning image
  // of this tick (the label view beside the mask; needs labels or mask).
  cv::Mat RenderMap() const;
  cv::Mat RenderPlanning() const;

 private:
  Suite suite_;
  PlannerNeeds sensors_;
  std::shared_ptr<const PreparedScenario> prepared_;
  PlannerVariant variant_;
  EpisodeSetup setup_;
  std::unique_ptr<EpisodeStepper> stepper_;
  std::vector<Eigen::Vector3d> path_;  // Poses at the ticks, for the map.
};

}  // namespace povbench
