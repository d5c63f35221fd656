// The table writers (report/table_writer.h): each format's escape and
// layout, against strings written by hand.
#include "report/table_writer.h"

#include <gtest/gtest.h>

namespace povbench {
namespace {

// Two groups (rows 0 and 2 begin one), a numeric column, bold cells.
TableModel Example() {
  TableModel t;
  t.columns = {{"Name", false}, {"Value", true}};
  t.rows = {{{"a"}, {"1", true}}, {{"b"}, {"2"}}, {{"c", true}, {"3", true}}};
  t.group_starts = {0, 2};
  return t;
}

// Every character some format treats specially.
constexpr const char* kNasty = "a|b,c\"d'e<f>g&h#i$j%k_l{m}n~o^p\\q";

TEST(MarkdownEscape, MakesOnlyThePipeLiteral) {
  EXPECT_EQ(MarkdownEscape("a|b||c"), "a\\|b\\|\\|c");
  EXPECT_EQ(MarkdownEscape(kNasty), "a\\|b,c\"d'e<f>g&h#i$j%k_l{m}n~o^p\\q");
}

TEST(CsvQuote, QuotesFieldsWithCommasQuotesOrLineBreaks) {
  EXPECT_EQ(CsvQuote("plain text; <0.001"), "plain text; <0.001");
  EXPECT_EQ(CsvQuote("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvQuote("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvQuote("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvQuote("cr\r"), "\"cr\r\"");
  EXPECT_EQ(CsvQuote(""), "");
}

TEST(LatexEscape, PrintsEachSpecialAsItself) {
  EXPECT_EQ(LatexEscape("# $ % & _ { }"), "\\# \\$ \\% \\& \\_ \\{ \\}");
  EXPECT_EQ(LatexEscape("~^\\"),
            "\\textasciitilde{}\\textasciicircum{}\\textbackslash{}");
  EXPECT_EQ(LatexEscape("Success [95% CI] a-b, <0.001 | \"q\""),
            "Success [95\\% CI] a-b, \\textless{}0.001 \\textbar{} \"q\"");
  // In OT1, LaTeX's default encoding, these print as other glyphs.
  EXPECT_EQ(LatexEscape("<>|"), "\\textless{}\\textgreater{}\\textbar{}");
}

TEST(HtmlEscape, EscapesAmpersandAngleBracketsAndBothQuotes) {
  EXPECT_EQ(HtmlEscape("a & b < c > d \"e\" 'f'"),
            "a &amp; b &lt; c &gt; d &quot;e&quot; &#39;f&#39;");
  EXPECT_EQ(HtmlEscape("&amp;"), "&amp;amp;");  // Text, not markup.
  EXPECT_EQ(HtmlEscape("path_m | 95% #1"), "path_m | 95% #1");
}

TEST(WriteTable, Markdown) {
  EXPECT_EQ(WriteTable(Example(), TableFormat::kMarkdown),
            "| Name | Value |\n"
            "| --- | ---: |\n"
            "| a | **1** |\n"
            "| b | 2 |\n"
            "| **c** | **3** |\n");
}

TEST(WriteTable, CsvListsBoldCellsInItsBoldColumnWhenTheTableHasOne) {
  TableModel t = Example();
  EXPECT_EQ(WriteTable(t, TableFormat::kCsv),
            "Name,Value\n"
            "a,1\n"
            "b,2\n"
            "c,3\n");
  t.bold_column = "best";
  EXPECT_EQ(WriteTable(t, TableFormat::kCsv),
            "Name,Value,best\n"
            "a,1,Value\n"
            "b,2,\n"
            "c,3,Name;Value\n");
}

TEST(WriteTable, LatexRulesBetweenGroups) {
  EXPECT_EQ(WriteTable(Example(), TableFormat::kLatex),
            "\\begin{tabular}{lr}\n"
            "\\toprule\n"
            "Name & Value \\\\\n"
            "\\midrule\n"
            "a & \\textbf{1} \\\\\n"
            "b & 2 \\\\\n"
            "\\midrule\n"
            "\\textbf{c} & \\textbf{3} \\\\\n"
            "\\bottomrule\n"
            "\\end{tabular}\n");
}

TEST(WriteTable, Html) {
  EXPECT_EQ(WriteTable(Example(), TableFormat::kHtml),
            "<table class=\"sortable\">\n"
            "<thead><tr><th>Name</th><th class=\"num\">Value</th></tr>"
            "</thead>\n"
            "<tbody>\n"
            "<tr><td>a</td><td class=\"num\"><b>1</b></td></tr>\n"
            "<tr><td>b</td><td class=\"num\">2</td></tr>\n"
            "<tr><td><b>c</b></td><td class=\"num\"><b>3</b></td></tr>\n"
            "</tbody></table>\n");
}

// Headers and cells alike go through the format's escape.
TEST(WriteTable, EveryFormatEscapesHeadersAndCells) {
  TableModel t;
  t.columns = {{"x|y & z", false}};
  t.rows = {{{"<a,b>"}}};
  EXPECT_EQ(WriteTable(t, TableFormat::kMarkdown),
            "| x\\|y & z |\n| --- |\n| <a,b> |\n");
  EXPECT_EQ(WriteTable(t, TableFormat::kCsv), "x|y & z\n\"<a,b>\"\n");
  EXPECT_EQ(WriteTable(t, TableFormat::kLatex),
            "\\begin{tabular}{l}\n\\toprule\nx\\textbar{}y \\& z \\\\\n"
            "\\midrule\n\\textless{}a,b\\textgreater{} \\\\\n\\bottomrule\n"
            "\\end{tabular}\n");
  EXPECT_EQ(WriteTable(t, TableFormat::kHtml),
            "<table class=\"sortable\">\n<thead><tr><th>x|y &amp; z</th>"
            "</tr></thead>\n<tbody>\n<tr><td>&lt;a,b&gt;</td></tr>\n"
            "</tbody></table>\n");
}

}  // namespace
}  // namespace povbench
