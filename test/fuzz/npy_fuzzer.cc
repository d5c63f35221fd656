// libFuzzer target over the .npy reader of BARN's files (and the BARN
// reference length of what it reads): any byte string is an integer array
// or an InputError; never a crash, leak, hang or other exception. Built by
// scripts/fuzz (clang), not by default.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/input_error.h"
#include "world/import/gazebo_import.h"
#include "world/import/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const povbench::NpyArray array = povbench::ParseNpy(
        std::string_view(reinterpret_cast<const char*>(data), size),
        "fuzz.npy");
    povbench::BarnReferenceLength(array, "fuzz.npy");
  } catch (const povbench::InputError&) {
  }
  return 0;
}
