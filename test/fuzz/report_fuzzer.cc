// libFuzzer target over the report reader, as table, gate and merge use
// it: any byte string is a report (then summarised, tabled, gated against
// itself and written back) or an InputError; never a crash, leak, hang or
// other exception. Built by scripts/fuzz (clang), not by default.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/input_error.h"
#include "common/json_node.h"
#include "report/gate.h"
#include "report/report.h"
#include "report/table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const povbench::Report report = povbench::ReportFromJson(
        povbench::ParseJsonText(text, "fuzz.json"), "fuzz.json");
    povbench::FormatTables(report, povbench::TableFormat::kMarkdown);
    povbench::ToJson(report).dump();
    try {
      povbench::FormatGate(
          povbench::Gate(report, report, povbench::GateRules{}, "fuzz.json"));
    } catch (const povbench::InputError&) {
    }
  } catch (const povbench::InputError&) {
  }
  return 0;
}
