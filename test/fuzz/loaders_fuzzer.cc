// libFuzzer target over the scenario and suite loaders: any byte string is
// either a valid scenario or suite, or an InputError; never a crash, leak,
// hang or other exception. Built by scripts/fuzz (clang), not by default.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "common/input_error.h"
#include "common/json_node.h"
#include "engine/suite.h"
#include "world/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const povbench::PlannerRegistry registry =
      povbench::PlannerRegistry::WithBuiltins();
  try {
    const nlohmann::json doc = povbench::ParseJsonText(text, "fuzz.json");
    try {
      povbench::ParseScenario(doc, "fuzz.json");
    } catch (const povbench::InputError&) {
    }
    try {
      povbench::ParseSuiteOrScenario(doc, "test/fuzz/fuzz.json", registry);
    } catch (const povbench::InputError&) {
    }
  } catch (const povbench::InputError&) {
  }
  return 0;
}
