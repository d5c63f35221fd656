// A broken plugin for the reliability tests: it claims five planners but
// returns no list. povbench must refuse it with one line, not crash.
#include "povbench/plugin_abi.h"

extern "C" {

uint32_t povbench_plugin_abi_version(void) {
  return POVBENCH_PLUGIN_ABI_VERSION;
}

const PovbenchPlannerInfo* povbench_plugin_planners(size_t* count) {
  *count = 5;
  return nullptr;
}

}  // extern "C"
