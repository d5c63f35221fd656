#pragma once

#include <string>
#include <string_view>

#include "report/table_model.h"

namespace povbench {

// The one way a table becomes text: the writer of `format`.
std::string WriteTable(const TableModel& table, TableFormat format);

// The writers, one file each, and the one escape of each format.

// GitHub-flavoured Markdown: a header row, `---:` under numeric columns,
// **bold**. The escape makes a cell's `|` literal (`\|`).
std::string WriteMarkdownTable(const TableModel& table);
std::string MarkdownEscape(std::string_view text);

// RFC 4180 CSV: bold cells named in the table's bold_column. The escape
// quotes a field holding a comma, a quote or a line break (quotes doubled).
std::string WriteCsvTable(const TableModel& table);
std::string CsvQuote(std::string_view text);

// A booktabs tabular, \midrule between groups, \textbf. The escape makes
// LaTeX's ten special characters (# $ % & _ { } ~ ^ \) and < > | (other glyphs
// in the default OT1 encoding) print as themselves.
std::string WriteLatexTable(const TableModel& table);
std::string LatexEscape(std::string_view text);

// A sortable <table> of the results page. The escape makes & < > " and '
// text, in elements and in attribute values alike.
std::string WriteHtmlTable(const TableModel& table);
std::string HtmlEscape(std::string_view text);

}  // namespace povbench
