#include "python/env_core.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/random.h"
#include "render/map_render.h"
#include "render/planning_render.h"
#include "world/sensors/navigability_mask.h"

namespace povbench {

namespace {

const SuiteScenario& FindScenario(const Suite& suite, const std::string& name) {
  if (name.empty()) {
    return suite.scenarios.front();
  }
  std::string known;
  for (const SuiteScenario& s : suite.scenarios) {
    if (s.document.value("name", "") == name) {
      return s;
    }
    known += (known.empty() ? "" : ", ") + s.document.value("name", s.path);
  }
  throw InputError(
      suite.file, "scenario",
      "no scenario named \"" + name + "\" (the suite has " + known + ")");
}

}  // namespace

EnvCore::EnvCore(const LoadedSuite& suite, const std::string& scenario,
                 const PlannerNeeds& sensors)
    : suite_(suite.suite),
      sensors_(sensors),
      prepared_(std::make_shared<const PreparedScenario>(
          PrepareScenario(FindScenario(suite_, scenario), suite_.seed))) {
  variant_.name = "env";
  if (prepared_->pairs.empty()) {
    throw InputError(suite_.file, "pairs", "the scenario has no pairs");
  }
}

EnvCore::EnvCore(const EnvCore& other)
    : suite_(other.suite_),
      sensors_(other.sensors_),
      prepared_(other.prepared_),
      variant_(other.variant_) {}

const EpisodeStepper& EnvCore::episode() const {
  if (!stepper_) {
    throw std::logic_error("call reset() before step()");
  }
  return *stepper_;
}

void EnvCore::Reset(int pair, std::optional<uint64_t> seed) {
  if (pair < 0 || pair >= pair_count()) {
    throw InputError(prepared_->scenario.file, "pair",
                     "no pair " + std::to_string(pair) + " (the scenario has " +
                         std::to_string(pair_count()) + ")");
  }
  stepper_.reset();
  setup_ = MakeEpisodeSetup(suite_, *prepared_, pair, 0, variant_);
  if (seed) {
    setup_.seed = DeriveSeed(setup_.seed, {HashString("env"), *seed});
  }
  stepper_ = std::make_unique<EpisodeStepper>(setup_, sensors_);
  path_.clear();
  const Pose2& p = stepper_->tick_pose();
  path_.emplace_back(p.x, p.y, p.yaw);
}

void EnvCore::Step(const Action& action) {
  if (!stepper_ || stepper_->done()) {
    throw std::logic_error("the episode has ended: call reset()");
  }
  if (stepper_->Command(action)) {
    stepper_->RunToNextTick();
  }
  const Pose2 p = stepper_->pose();
  path_.emplace_back(p.x, p.y, p.yaw);
}

cv::Mat EnvCore::RenderMap() const {
  const EpisodePair& pair = episode().setup().pair;
  MapTrack track{"env", path_, TrackColour(0),
                 episode().done() && !episode().Result().success()};
  cv::Mat bgr =
      povbench::RenderMap(prepared_->scenario, pair.start, pair.goal, {track});
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

cv::Mat EnvCore::RenderPlanning() const {
  const EpisodeStepper& e = episode();
  if (e.frame() == nullptr) {
    throw std::invalid_argument(
        "the planning image needs a camera sensor (mask, labels or depth)");
  }
  Observation obs = e.observation();
  if (obs.mask.empty()) {
    NavigabilityMask(e.frame()->labels, prepared_->scenario.navigable,
                     &obs.mask);
  }
  cv::Mat bgr = RenderPlanningImage(e.frame()->labels, obs, PlannerTrace());
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace povbench
