// BM_PovNavAct/640x480 and BM_IdwaAct/640x480: one planner action on
// frames recorded in env3 and env5 (pair starts, facing the goal), with the
// default parameters; .../size/WxH the same at other image sizes (the cost
// curve); and POVNav's stages alone, for their shares.
#include <map>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>

#include "planners/povnav/free_space.h"
#include "planners/povnav/objectives.h"
#include "planners/povnav/pareto.h"
#include "planners/povnav/pog.h"
#include "planners/registry/registry.h"
#include "planners/vision/horizon.h"
#include "test/bench/bench_scenes.h"
#include "test/bench/recorded_frames.h"

namespace povbench {
namespace {

const RecordedFrames& Frames() {
  static const RecordedFrames frames = RecordFrames({"env3", "env5"});
  return frames;
}

// Frames at every sweep size, recorded once (immutable after).
const RecordedFrames& FramesAt(int width, int height) {
  static const std::map<std::pair<int, int>, RecordedFrames> sweep = [] {
    std::map<std::pair<int, int>, RecordedFrames> frames;
    for (const auto& [w, h] : kImageSweepSizes) {
      frames.emplace(std::pair{w, h}, RecordFrames({"env3", "env5"}, 16, w, h));
    }
    return frames;
  }();
  return sweep.at({width, height});
}

void PlannerActOn(benchmark::State& state, const RecordedFrames& rec,
                  const std::string& type, const nlohmann::json& params) {
  const PlannerRegistry registry = PlannerRegistry::WithBuiltins();
  const PlannerInfo& info = registry.Get(type, "bench", "type");
  const PlannerContext context{rec.camera, rec.robot, 0.1};
  // One planner per frame, so that no frame sees another's memory of the
  // previous tick.
  std::vector<std::unique_ptr<Planner>> planners;
  for (size_t i = 0; i < rec.frames.size(); ++i) {
    planners.push_back(info.create(
        ResolveParams(info.params, params, "bench", "params"), context));
  }
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i % rec.frames.size();
    const Action a = planners[k]->Act(ObservationOf(rec, k), nullptr);
    benchmark::DoNotOptimize(a);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void PlannerAct(benchmark::State& state, const std::string& type,
                const nlohmann::json& params) {
  PlannerActOn(state, Frames(), type, params);
}

// The action against image size, with the default parameters.
void PlannerActAtSize(benchmark::State& state, const std::string& type,
                      int width, int height) {
  PlannerActOn(state, FramesAt(width, height), type, nlohmann::json::object());
}

void StageHorizon(benchmark::State& state) {
  const RecordedFrames& rec = Frames();
  std::vector<int> psi;
  size_t i = 0;
  for (auto _ : state) {
    VisualHorizon(rec.frames[i++ % rec.frames.size()].mask, &psi);
    benchmark::DoNotOptimize(psi.data());
  }
}

void StageFreeSpace(benchmark::State& state) {
  const RecordedFrames& rec = Frames();
  std::vector<std::vector<int>> psis;
  for (const auto& f : rec.frames)
    psis.push_back(VisualHorizon(f.mask));
  const povnav::RowClearance clearance =
      povnav::FootprintClearance(rec.camera, rec.robot.footprint.y(), 0.1);
  povnav::FreeSpace free;
  size_t i = 0;
  for (auto _ : state) {
    free.Compute(psis[i++ % psis.size()], rec.camera.height(), clearance,
                 0.5 * rec.camera.width(), 3);
    benchmark::DoNotOptimize(free.top_row());
  }
}

void StagePareto(benchmark::State& state) {
  const RecordedFrames& rec = Frames();
  const povnav::PlanningFrame frame = povnav::PlanningFrame::BottomCentre(
      rec.camera.width(), rec.camera.height());
  std::vector<std::vector<int>> psis;
  for (const auto& f : rec.frames)
    psis.push_back(VisualHorizon(f.mask));
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % psis.size();
    const auto& g = rec.frames[k].goal_body;
    const povnav::Pog pog =
        povnav::PeripheralOpticGoal(std::atan2(g.y(), g.x()), frame);
    const auto pixels = povnav::HorizonPixels(psis[k], frame, pog.angle);
    std::vector<povnav::Objectives> objectives;
    objectives.reserve(pixels.size());
    for (const auto& p : pixels)
      objectives.push_back({p.f1, p.f2});
    benchmark::DoNotOptimize(povnav::ParetoOptimal(objectives).size());
  }
}

const bool kRegistered = [] {
  const nlohmann::json defaults = nlohmann::json::object();
  benchmark::RegisterBenchmark("BM_PovNavAct/640x480", PlannerAct,
                               std::string("povnav"), defaults)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_IdwaAct/640x480", PlannerAct,
                               std::string("idwa"), defaults)
      ->Unit(benchmark::kMicrosecond);
  // What the out-of-view memory and the mask filter cost.
  benchmark::RegisterBenchmark("BM_PovNavAct/640x480/no_memory", PlannerAct,
                               std::string("povnav"),
                               nlohmann::json{{"safety_memory", 0}})
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PovNavAct/640x480/mask_median_2", PlannerAct,
                               std::string("povnav"),
                               nlohmann::json{{"mask_median", 2}})
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PovNavStage/horizon", StageHorizon)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PovNavStage/free_space", StageFreeSpace)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PovNavStage/objectives_pareto", StagePareto)
      ->Unit(benchmark::kMicrosecond);
  for (const auto& [w, h] : kImageSweepSizes) {
    const std::string size = ImageSizeName(w, h);
    for (const auto& [name, type] :
         {std::pair{"BM_PovNavAct", "povnav"}, {"BM_IdwaAct", "idwa"}}) {
      benchmark::RegisterBenchmark(
          (std::string(name) + "/size/" + size).c_str(), PlannerActAtSize,
          std::string(type), w, h)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  return true;
}();

}  // namespace
}  // namespace povbench
