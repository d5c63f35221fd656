// A plugin built against another ABI version: povbench must refuse it.
#include <cstdint>

extern "C" uint32_t povbench_plugin_abi_version(void) {
  return 999u;
}
