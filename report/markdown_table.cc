// The Markdown writer of report/table_writer.h.
#include <sstream>

#include "report/table_writer.h"

namespace povbench {

std::string MarkdownEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += '\\';  // Else the cell would end here.
    }
    out += c;
  }
  return out;
}

std::string WriteMarkdownTable(const TableModel& table) {
  std::ostringstream out;
  out << "|";
  for (const TableColumn& c : table.columns) {
    out << " " << MarkdownEscape(c.header) << " |";
  }
  out << "\n|";
  for (const TableColumn& c : table.columns) {
    out << (c.numeric ? " ---: |" : " --- |");
  }
  out << "\n";
  for (const TableRow& row : table.rows) {
    out << "|";
    for (const TableCell& cell : row) {
      const std::string text = MarkdownEscape(cell.text);
      out << " " << (cell.bold ? "**" + text + "**" : text) << " |";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace povbench
