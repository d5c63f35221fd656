#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace povbench {

// The formats of every table povbench writes (report/table_writer.h).
// kHtml: sortable <table>s for the results page (report/html_page.h).
enum class TableFormat { kMarkdown, kCsv, kLatex, kHtml };

struct TableColumn {
  std::string header;
  bool numeric = false;  // Right-aligned; the page sorts it by number.
};

struct TableCell {
  std::string text;   // As people read it: each writer escapes it.
  bool bold = false;  // Marked: the best of its group, a failed check.
};
using TableRow = std::vector<TableCell>;

// A table as the comparison tables, the power analysis and the gate build
// it, before any format: a writer (report/table_writer.h) turns it into
// Markdown, CSV, LaTeX or HTML.
struct TableModel {
  std::vector<TableColumn> columns;
  std::vector<TableRow> rows;  // Each of columns.size() cells.
  // The rows that begin a group (a scenario's rows); LaTeX draws a rule
  // above each but the first row.
  std::vector<size_t> group_starts;
  // What bold means ("best"). CSV has no bold: when this is set, a last
  // column of this name lists each row's bold cells by header.
  std::string bold_column;
};

}  // namespace povbench
