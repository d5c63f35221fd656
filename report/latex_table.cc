// The LaTeX writer of report/table_writer.h.
#include <algorithm>
#include <sstream>

#include "report/table_writer.h"

namespace povbench {

std::string LatexEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '#':
      case '$':
      case '%':
      case '&':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      // These have no backslash form that prints them; < > | would print
      // as other glyphs in LaTeX's default (OT1) font encoding.
      case '<':
        out += "\\textless{}";
        break;
      case '>':
        out += "\\textgreater{}";
        break;
      case '|':
        out += "\\textbar{}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string WriteLatexTable(const TableModel& table) {
  const auto& starts = table.group_starts;
  std::ostringstream out;
  out << "\\begin{tabular}{";
  for (const TableColumn& c : table.columns) {
    out << (c.numeric ? "r" : "l");
  }
  out << "}\n\\toprule\n";
  for (size_t i = 0; i < table.columns.size(); ++i) {
    out << (i ? " & " : "") << LatexEscape(table.columns[i].header);
  }
  out << " \\\\\n\\midrule\n";
  for (size_t r = 0; r < table.rows.size(); ++r) {
    if (r > 0 && std::find(starts.begin(), starts.end(), r) != starts.end()) {
      out << "\\midrule\n";
    }
    const TableRow& row = table.rows[r];
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string text = LatexEscape(row[i].text);
      out << (i ? " & " : "")
          << (row[i].bold ? "\\textbf{" + text + "}" : text);
    }
    out << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n";
  return out.str();
}

}  // namespace povbench
