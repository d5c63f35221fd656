// An example external planner, built as a shared library and loaded with
// `povbench run --plugin build/libpovbench_goal_seeker.so`. It turns towards
// the goal and drives while the ground just ahead is navigable: a template
// for your own plugin (see planners/api/plugin_abi.h, installed as
// povbench/plugin_abi.h), not a good planner.
#include <cmath>
#include <cstdio>
#include <new>

#include "povbench/plugin_abi.h"

namespace {

struct GoalSeeker {
  double gain;
  double speed;
};

const PovbenchParam kParams[] = {
    {"gain", 1.0, 0.0, 10.0, "omega per rad of goal bearing"},
    {"speed", 0.5, 0.0, 1.0, "fraction of v_max when the way is clear"},
};

void* Create(const double* values, char* error, size_t error_size) {
  if (values[1] < 0.0) {
    std::snprintf(error, error_size, "speed must be >= 0");
    return nullptr;
  }
  return new (std::nothrow) GoalSeeker{values[0], values[1]};
}

// True when the bottom-centre quarter of the mask is navigable.
bool ClearAhead(const PovbenchObservation* o) {
  for (int v = o->height * 3 / 4; v < o->height; ++v) {
    const uint8_t* row = o->mask + static_cast<size_t>(v) * o->mask_stride;
    for (int u = o->width * 3 / 8; u < o->width * 5 / 8; ++u) {
      if (row[u] < 128) {
        return false;
      }
    }
  }
  return true;
}

int Act(void* state, const PovbenchObservation* o, PovbenchAction* action,
        char* error, size_t error_size) {
  const auto* self = static_cast<const GoalSeeker*>(state);
  if (o->mask == nullptr) {
    std::snprintf(error, error_size, "no mask in the observation");
    return 1;
  }
  const double bearing = std::atan2(o->goal_y, o->goal_x);
  const double omega = self->gain * bearing;
  action->omega = std::fmax(-o->omega_max, std::fmin(o->omega_max, omega));
  const bool facing = std::fabs(bearing) < 0.5;
  const bool arrived = std::hypot(o->goal_x, o->goal_y) <= o->goal_tolerance;
  action->v =
      (facing && !arrived && ClearAhead(o)) ? self->speed * o->v_max : 0.0;
  return 0;
}

void Destroy(void* state) {
  delete static_cast<GoalSeeker*>(state);
}

const PovbenchPlannerInfo kPlanners[] = {
    {"goal-seeker", "Example plugin: turn to the goal, drive when clear",
     kParams, 2, POVBENCH_NEEDS_MASK, Create, Act, Destroy},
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
