#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/random.h"
#include "python/env_core.h"

namespace povbench {

// The last result of one environment of a VectorEnv and whether its
// episode ended at the last step (it has already been reset then).
struct VectorSlot {
  std::unique_ptr<EnvCore> env;
  Rng pairs{0};           // Draws each new episode's pair.
  uint64_t seed = 0;      // The environment's own seed.
  uint64_t episodes = 0;  // Started so far.
  double last_distance = 0.0;
  bool ended = false;   // The episode ended at the last step.
  EpisodeResult final;  // Its result, when it did.
};

// n environments stepped together on worker threads (no GIL needed): each
// applies its action and, when its episode ends, starts the next at once
// (a pair drawn from its own stream, the noise seeded by its seed and
// episode count), as EnvPool's and Gymnasium's vector environments do.
class VectorEnvCore {
 public:
  // Environment i runs scenario i % scenarios.size() (ids of `suite`).
  VectorEnvCore(const LoadedSuite& suite,
                const std::vector<std::string>& scenarios, int n,
                const PlannerNeeds& sensors, uint64_t seed, int jobs);

  int size() const { return static_cast<int>(slots_.size()); }
  VectorSlot& slot(int i) { return slots_[i]; }
  const VectorSlot& slot(int i) const { return slots_[i]; }

  // Resets every environment (seeded anew when `seed` is given).
  void ResetAll(std::optional<uint64_t> seed);
  // actions: n (v, omega) pairs. Calls `after(i)` on the worker that
  // stepped environment i, once it is stepped (and reset if it ended), to
  // copy its observation out while the others still run.
  void Step(const double* actions, const std::function<void(int)>& after);

 private:
  void StartEpisode(VectorSlot& slot);

  std::vector<VectorSlot> slots_;
  int jobs_;
};

}  // namespace povbench
