#include "report/table_writer.h"

namespace povbench {

std::string WriteTable(const TableModel& table, TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown:
      return WriteMarkdownTable(table);
    case TableFormat::kCsv:
      return WriteCsvTable(table);
    case TableFormat::kLatex:
      return WriteLatexTable(table);
    case TableFormat::kHtml:
      return WriteHtmlTable(table);
  }
  return "";
}

}  // namespace povbench
