// libFuzzer target over the Gazebo (SDF) world importer: any byte string
// is a world or an InputError; never a crash, leak, hang or other
// exception. Built by scripts/fuzz (clang), not by default.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/input_error.h"
#include "world/import/gazebo_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    povbench::ImportGazeboWorldText(text, "fuzz.world",
                                    povbench::GazeboImportOptions{});
  } catch (const povbench::InputError&) {
  }
  return 0;
}
