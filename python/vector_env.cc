#include "python/vector_env.h"

#include <algorithm>
#include <atomic>
#include <thread>

namespace povbench {

VectorEnvCore::VectorEnvCore(const LoadedSuite& suite,
                             const std::vector<std::string>& scenarios, int n,
                             const PlannerNeeds& sensors, uint64_t seed,
                             int jobs)
    : jobs_(std::max(1, jobs > 0 ? jobs
                                 : static_cast<int>(
                                       std::thread::hardware_concurrency()))) {
  // One prepared scenario per name, shared by copy (pairs cost shortest
  // paths to draw).
  std::vector<std::unique_ptr<EnvCore>> prototypes;
  for (const std::string& name : scenarios) {
    prototypes.push_back(std::make_unique<EnvCore>(suite, name, sensors));
  }
  slots_.resize(n);
  for (int i = 0; i < n; ++i) {
    const EnvCore& proto = *prototypes[i % prototypes.size()];
    slots_[i].env = std::make_unique<EnvCore>(proto);
  }
  ResetAll(seed);
}

void VectorEnvCore::StartEpisode(VectorSlot& slot) {
  const int pair = slot.pairs.UniformInt(slot.env->pair_count());
  slot.env->Reset(pair, DeriveSeed(slot.seed, {slot.episodes}));
  ++slot.episodes;
  slot.last_distance = slot.env->episode().goal_distance();
}

void VectorEnvCore::ResetAll(std::optional<uint64_t> seed) {
  for (size_t i = 0; i < slots_.size(); ++i) {
    VectorSlot& s = slots_[i];
    if (seed) {
      s.seed = DeriveSeed(*seed, {HashString("vector-env"), i});
      s.pairs = Rng(s.seed);
      s.episodes = 0;
    }
    s.ended = false;
    StartEpisode(s);
  }
}

void VectorEnvCore::Step(const double* actions,
                         const std::function<void(int)>& after) {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next++) < slots_.size();) {
      VectorSlot& s = slots_[i];
      s.last_distance = s.env->episode().goal_distance();
      s.env->Step({actions[2 * i], actions[2 * i + 1]});
      s.ended = s.env->episode().done();
      if (s.ended) {
        s.final = s.env->Result();
        StartEpisode(s);
      }
      if (after) {
        after(static_cast<int>(i));
      }
    }
  };
  const int threads = std::min<int>(jobs_, static_cast<int>(slots_.size()));
  std::vector<std::jthread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(work);
  }
  work();  // The calling thread works too.
}

}  // namespace povbench
