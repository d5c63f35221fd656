#include "app/table_options.h"

#include "app/did_you_mean.h"
#include "common/input_error.h"

namespace povbench {

TableFormat ParseTableFormat(const std::string& text) {
  if (text == "md" || text == "markdown")
    return TableFormat::kMarkdown;
  if (text == "csv")
    return TableFormat::kCsv;
  if (text == "latex" || text == "tex")
    return TableFormat::kLatex;
  throw InputError("povbench table", "--format",
                   UnknownValue("format", text, {"md", "csv", "latex"}));
}

TableLayout ParseTableLayout(const std::string& text) {
  if (text == "long")
    return TableLayout::kLong;
  if (text == "wide")
    return TableLayout::kWide;
  throw InputError("povbench table", "--layout",
                   UnknownValue("layout", text, {"long", "wide"}));
}

ComputeColumns ParseComputeColumns(const std::string& text) {
  if (text == "wall")
    return ComputeColumns::kWall;
  if (text == "cpu")
    return ComputeColumns::kCpu;
  if (text == "both")
    return ComputeColumns::kBoth;
  throw InputError("povbench table", "--compute",
                   UnknownValue("clock", text, {"wall", "cpu", "both"}));
}

}  // namespace povbench
