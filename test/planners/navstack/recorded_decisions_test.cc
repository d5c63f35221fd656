// nav-stack's local decisions on recorded laser episodes must stay exactly
// what they were before its costs became critics (the issue "one list per
// concept"): test/planners/navstack/recorded_decisions.txt was written by the
// LocalPlanner of that time (POVBENCH_RECORD_DECISIONS=1 rewrites it; only do
// that on purpose). A small stack (the costmaps fed by the episode's scans,
// A* replanned at 2 Hz, the local planner's action commanded) drives
// episodes in a few BARN worlds; for each tick the file holds the local
// decision (mode, action, cost, counts, local goal) and a digest of every
// candidate's score and arc, as exact hexadecimal doubles. The local
// planner keeps its flags from tick to tick, so its rotations, stuck
// directions and escapes are recorded as they happen in episodes.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/episode_stepper.h"
#include "engine/prepared_scenario.h"
#include "engine/suite.h"
#include "planners/navstack/costmap.h"
#include "planners/navstack/global_planner.h"
#include "planners/navstack/local_planner.h"
#include "planners/registry/registry.h"

namespace povbench::navstack {
namespace {

using Eigen::Vector2d;

// Ticks recorded per world (20 Hz: 12 s), fewer when the episode ends.
constexpr int kTicks = 240;
// Ticks between replans (2 Hz, nav-stack's planner_frequency).
constexpr int kReplanTicks = 10;

std::string Hex(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", x);
  return buffer;
}

// FNV-1a over every candidate's score and its arc's points.
std::string Digest(const LocalPlanner& planner) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&h](double x) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(&x);
    for (size_t i = 0; i < sizeof x; ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
  };
  for (double score : planner.arc_scores()) {
    add(score);
  }
  for (const std::vector<Vector2d>& arc : planner.arcs()) {
    for (const Vector2d& p : arc) {
      add(p.x());
      add(p.y());
    }
  }
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx",
                static_cast<unsigned long long>(h));
  return buffer;
}

std::string Line(const std::string& at, const LocalDecision& d,
                 const LocalPlanner& planner) {
  return at + " " + d.mode + " " + Hex(d.action.v) + " " + Hex(d.action.omega) +
         " cost " + Hex(d.cost) + " n " + std::to_string(d.candidates) + " " +
         std::to_string(d.valid_candidates) + " goal " + Hex(d.local_goal.x()) +
         " " + Hex(d.local_goal.y()) + " " + Digest(planner);
}

// The few parts of nav-stack that feed its local planner, with BARN's
// footprint (0.42 x 0.33 m padded by 0.1 m) and costmaps.
class SmallStack {
 public:
  SmallStack()
      : local_planner_(LocalPlannerSpec()), shadow_(LocalPlannerSpec()) {
    local_planner_.RecordArcs(true);
    shadow_.RecordArcs(false);
  }

  // This tick's local decision from the observation; `line` describes it.
  Action Tick(const Observation& o, int tick, const std::string& at,
              std::string* line) {
    const Pose2& pose = o.odometry;
    if (!local_) {
      global_ = std::make_unique<Costmap>(CostmapSpec(), 40.0, pose.xy());
      local_ = std::make_unique<Costmap>(CostmapSpec(), 10.0, pose.xy());
      goal_ = pose.Apply(o.goal_body);
    }
    local_->Recentre(pose.xy());
    global_->Update(pose, *o.scan);
    local_->Update(pose, *o.scan);
    global_->Inflate(pose.xy(), CostmapSpec().raytrace_range + 0.5);
    local_->Inflate();
    if (tick % kReplanTicks == 0 || replan_) {
      std::vector<Vector2d> plan =
          global_planner_.Plan(*global_, pose.xy(), goal_);
      if (!plan.empty()) {
        plan_ = std::move(plan);
      }
    }
    const LocalDecision d = local_planner_.Decide(*local_, pose, plan_, o.v,
                                                  o.omega, o.dt, o.robot);
    // Recording the arcs must change no decision.
    const LocalDecision s =
        shadow_.Decide(*local_, pose, plan_, o.v, o.omega, o.dt, o.robot);
    EXPECT_EQ(Hex(s.action.v) + Hex(s.action.omega) + Hex(s.cost) + s.mode,
              Hex(d.action.v) + Hex(d.action.omega) + Hex(d.cost) + d.mode)
        << at;
    *line = Line(at, d, local_planner_);
    replan_ = !d.valid;
    return d.valid ? d.action : Action{};
  }

 private:
  std::unique_ptr<Costmap> global_, local_;
  GlobalPlanner global_planner_;
  LocalPlanner local_planner_, shadow_;
  std::vector<Vector2d> plan_;
  Vector2d goal_ = Vector2d::Zero();
  bool replan_ = false;
};

// The first kTicks ticks of BARN's pair in each world, its first trial.
std::string RecordDecisions() {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  std::ostringstream out;
  for (const char* world : {"world_1", "world_50", "world_148", "world_253"}) {
    const Suite suite = LoadSuiteOrScenario(
        std::string(POVBENCH_SOURCE_DIR) + "/scenarios/barn/" + world + ".json",
        registry);
    const PreparedScenario ps = PrepareScenario(suite.scenarios[0], suite.seed);
    PlannerVariant variant;
    variant.name = "recorded";
    const EpisodeSetup setup = MakeEpisodeSetup(suite, ps, 0, 0, variant);
    PlannerNeeds needs;
    needs.laser = true;
    EpisodeStepper episode(setup, needs);
    SmallStack stack;
    for (int tick = 0; tick < kTicks && !episode.done(); ++tick) {
      std::string line;
      const Action a =
          stack.Tick(episode.observation(), tick,
                     std::string(world) + " " + std::to_string(tick), &line);
      out << line << "\n";
      if (!episode.Command(a)) {
        break;
      }
      episode.RunToNextTick();
    }
  }
  return out.str();
}

TEST(NavStackRecordedDecisions, SameAsBeforeTheCritics) {
  const std::string file = std::string(POVBENCH_SOURCE_DIR) +
                           "/test/planners/navstack/recorded_decisions.txt";
  const std::string got = RecordDecisions();
  if (std::getenv("POVBENCH_RECORD_DECISIONS") != nullptr) {
    std::ofstream(file) << got;
    GTEST_SKIP() << "rewrote " << file;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in.good()) << file;
  std::istringstream actual(got);
  std::string want_line, got_line;
  int lines = 0;
  std::map<std::string, int> modes;
  while (std::getline(in, want_line)) {
    ASSERT_TRUE(std::getline(actual, got_line)) << "missing: " << want_line;
    EXPECT_EQ(got_line, want_line);
    ++lines;
    std::istringstream words(want_line);
    std::string world, tick, mode;
    words >> world >> tick >> mode;
    ++modes[mode];
  }
  EXPECT_FALSE(std::getline(actual, got_line)) << "extra: " << got_line;
  EXPECT_GE(lines, 400);
  // Mostly forward arcs, with in-place rotations and escapes among them.
  EXPECT_GE(modes["forward"], lines / 2);
  EXPECT_GE(modes["rotate"], 1);
  EXPECT_GE(modes["escape"], 1);
}

}  // namespace
}  // namespace povbench::navstack
