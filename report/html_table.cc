// The HTML writer of report/table_writer.h.
#include <sstream>

#include "report/table_writer.h"

namespace povbench {

std::string HtmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// The page's script sorts a column on a click of its header by the number
// a cell starts with, or its text.
std::string WriteHtmlTable(const TableModel& table) {
  std::ostringstream out;
  out << "<table class=\"sortable\">\n<thead><tr>";
  for (const TableColumn& c : table.columns) {
    out << "<th" << (c.numeric ? " class=\"num\"" : "") << ">"
        << HtmlEscape(c.header) << "</th>";
  }
  out << "</tr></thead>\n<tbody>\n";
  for (const TableRow& row : table.rows) {
    out << "<tr>";
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string text = HtmlEscape(row[i].text);
      out << "<td" << (table.columns[i].numeric ? " class=\"num\"" : "") << ">"
          << (row[i].bold ? "<b>" + text + "</b>" : text) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

}  // namespace povbench
