// A plugin whose planners misbehave on purpose, for the reliability tests
// (test/reliability/): each drives towards the goal for `after` calls, then
// does what its name says. Under process isolation (`--isolate plugins`)
// every one of them must end only its own episode.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <thread>
#include <vector>

#include "povbench/plugin_abi.h"

namespace {

enum class Mode {
  kThrows,
  kNan,
  kSegfault,
  kAbort,
  kExit,
  kHang,
  kSlow,
  kHuge
};

struct Misbehaving {
  Mode mode;
  int after;
  int calls;
  double sleep_ms;
};

const PovbenchParam kParams[] = {
    {"after", 2.0, 0.0, 1e6, "well-behaved calls before misbehaving"},
    {"sleep_ms", 50.0, 0.0, 1e7, "slow: the time each call takes, ms"},
};

template <Mode kMode>
void* Create(const double* values, char* /*error*/, size_t /*error_size*/) {
  return new (std::nothrow)
      Misbehaving{kMode, static_cast<int>(values[0]), 0, values[1]};
}

// Not inlined away: the compiler must not prove the null write unreachable.
volatile int* volatile null_pointer = nullptr;

void Misbehave(Misbehaving* self, PovbenchAction* action) {
  switch (self->mode) {
    case Mode::kThrows:
      // An exception through a C boundary is itself undefined; a plugin
      // that reports failure does it through act's return value.
      throw std::runtime_error("misbehaving plugin threw");
    case Mode::kNan:
      action->v = std::nan("");
      return;
    case Mode::kSegfault:
      *null_pointer = 1;
      return;
    case Mode::kAbort:
      std::abort();
    case Mode::kExit:
      std::exit(0);
    case Mode::kHang:
      for (;;) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
    case Mode::kSlow:
      std::this_thread::sleep_for(
          std::chrono::duration<double, std::milli>(self->sleep_ms));
      return;
    case Mode::kHuge: {
      // Touch every page, so that a memory limit (not overcommit) stops it.
      std::vector<char*> blocks;
      for (;;) {
        char* block = static_cast<char*>(std::malloc(64 << 20));
        if (block == nullptr) {
          throw std::bad_alloc();
        }
        std::memset(block, 1, 64 << 20);
        blocks.push_back(block);
      }
    }
  }
}

int Act(void* state, const PovbenchObservation* o, PovbenchAction* action,
        char* /*error*/, size_t /*error_size*/) {
  auto* self = static_cast<Misbehaving*>(state);
  const double bearing = std::atan2(o->goal_y, o->goal_x);
  action->omega = std::fmax(-o->omega_max, std::fmin(o->omega_max, bearing));
  action->v = std::fabs(bearing) < 0.5 ? 0.5 * o->v_max : 0.0;
  if (self->calls++ >= self->after) {
    Misbehave(self, action);
  }
  return 0;
}

void Destroy(void* state) {
  delete static_cast<Misbehaving*>(state);
}

#define POVBENCH_MISBEHAVING(name, mode)                                 \
  {                                                                      \
    name, "Test plugin: misbehaves after `after` calls", kParams, 2, 0u, \
        Create<mode>, Act, Destroy                                       \
  }

const PovbenchPlannerInfo kPlanners[] = {
    POVBENCH_MISBEHAVING("throws", Mode::kThrows),
    POVBENCH_MISBEHAVING("nan", Mode::kNan),
    POVBENCH_MISBEHAVING("segfault", Mode::kSegfault),
    POVBENCH_MISBEHAVING("abort", Mode::kAbort),
    POVBENCH_MISBEHAVING("exit", Mode::kExit),
    POVBENCH_MISBEHAVING("hang", Mode::kHang),
    POVBENCH_MISBEHAVING("slow", Mode::kSlow),
    POVBENCH_MISBEHAVING("huge-alloc", Mode::kHuge),
};

}  // namespace

extern "C" {

uint32_t povbench_plugin_abi_version(void) {
  return POVBENCH_PLUGIN_ABI_VERSION;
}

const PovbenchPlannerInfo* povbench_plugin_planners(size_t* count) {
  *count = sizeof(kPlanners) / sizeof(kPlanners[0]);
  return kPlanners;
}

}  // extern "C"
