#pragma once

#include <string>

#include "report/table.h"

namespace povbench {

// Parses --format ("md", "csv", "latex") and --layout ("long", "wide");
// throws InputError naming the option.
TableFormat ParseTableFormat(const std::string& text);
TableLayout ParseTableLayout(const std::string& text);
// --compute: "wall", "cpu" or "both".
ComputeColumns ParseComputeColumns(const std::string& text);

}  // namespace povbench
