// The CSV writer of report/table_writer.h.
#include <sstream>

#include "report/table_writer.h"

namespace povbench {

std::string CsvQuote(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
    return std::string(text);
  }
  std::string quoted = "\"";
  for (char c : text) {
    quoted += c;
    if (c == '"') {
      quoted += '"';
    }
  }
  return quoted + "\"";
}

namespace {

// The headers of a row's bold cells, for a format without bold.
std::string BoldHeaders(const TableModel& table, const TableRow& row) {
  std::string names;
  for (size_t i = 0; i < row.size(); ++i) {
    if (row[i].bold) {
      names += (names.empty() ? "" : ";") + table.columns[i].header;
    }
  }
  return names;
}

}  // namespace

std::string WriteCsvTable(const TableModel& table) {
  const bool marks = !table.bold_column.empty();
  std::ostringstream out;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    out << (i ? "," : "") << CsvQuote(table.columns[i].header);
  }
  out << (marks ? "," + CsvQuote(table.bold_column) : "") << "\n";
  for (const TableRow& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "") << CsvQuote(row[i].text);
    }
    out << (marks ? "," + CsvQuote(BoldHeaders(table, row)) : "") << "\n";
  }
  return out.str();
}

}  // namespace povbench
