#include "report/html_page.h"

#include <sstream>

#include "common/palette.h"
#include "report/comparison_tables.h"
#include "report/page_assets.h"
#include "report/page_data.h"
#include "report/page_figures.h"
#include "report/table.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

// A table in a box of its own that scrolls sideways when the table is
// wider than the window, so that the page itself never does.
std::string Boxed(const std::string& table) {
  return "<div class=\"tablebox\">" + table + "</div>\n";
}

// Which p values the table shows, and what the tests are.
std::string PairedTestsIntro(const Report& report, PAdjustment adjustment) {
  std::string intro =
      "<h2>Paired tests</h2>\n<p>McNemar's exact test on success, "
      "Wilcoxon's signed-rank test on path length over the pairs both "
      "completed";
  if (ComparesRepeats(report)) {
    intro +=
        "; with repeats the tests of record are the paired sign-flip "
        "permutation tests on per-pair success probabilities and on "
        "per-pair mean path lengths (last columns)";
  }
  intro += ". <span id=\"adjustment\">";
  if (adjustment == PAdjustment::kHolm) {
    intro +=
        "The p values are Holm-adjusted for multiple comparisons: each "
        "test's column is one family, over the " +
        std::to_string(report.comparisons.size()) +
        " rows of this table (a column's tests that were not run, "
        "shown -, are not counted). <code>povbench html --adjust "
        "none</code> shows them unadjusted.";
  } else {
    intro += "The p values are not adjusted for multiple comparisons (" +
             std::to_string(report.comparisons.size()) +
             " rows of tests: some will be small by chance); "
             "<code>povbench html --adjust holm</code> adjusts them.";
  }
  return intro + "</span></p>\n";
}

// Every planner in its colour, once for all the figures.
std::string PlannerLegend(const Report& report) {
  std::string out = "<ul class=\"legend planners\">";
  const std::vector<std::string> planners =
      SummaryOrder(report, &SummaryRow::planner);
  for (size_t i = 0; i < planners.size(); ++i) {
    out += "<li><span style=\"background:" + HexColour(TrackRgb(i)) +
           "\"></span>" + HtmlEscape(planners[i]) + "</li>";
  }
  return out + "</ul>\n";
}

std::string Figures(const Report& report) {
  return "<h2>Figures</h2>\n" + PlannerLegend(report) +
         "<p>Bars: the estimate; whiskers: its 95 % interval (success: "
         "Wilson's, or with repeats a bootstrap over pairs; SPL: a "
         "bootstrap over pairs).</p>\n<div class=\"figures\">" +
         SuccessBarChart(report) + SplBarChart(report) +
         "</div>\n<h3>Distributions</h3>\n<p>Box plots per scenario and "
         "planner: the box holds the middle half of the episodes "
         "(quartiles), the line is the median, whiskers reach the furthest "
         "episode within 1.5 box lengths, dots are the episodes beyond. "
         "Time and path length are of the successful episodes, least "
         "clearance of every episode.</p>\n<div id=\"distributions\"></div>\n";
}

std::string EpisodesSection() {
  return "<h2>Episodes</h2>\n<p>Failures first. Click one to open its map "
         "with every planner's trajectory on that pair, and replay it; the "
         "page's address then names it (#scenario/pair/trial/planner), to "
         "link to.</p>\n<div class=\"layout\"><div class=\"scroll\"><table "
         "id=\"episodes\" class=\"sortable\"><thead><tr><th>Scenario</th>"
         "<th>Pair</th><th>Trial</th><th>Planner</th><th>Outcome</th>"
         "<th>Time s</th><th>Path m</th><th>SPL</th><th>Why it ended</th>"
         "</tr></thead><tbody></tbody></table></div><div id=\"map\"></div>"
         "</div>\n";
}

// The data as the content of a <script> element: "</" cannot end it
// early, JSON may write it as "<\/".
std::string ScriptSafe(std::string json) {
  for (size_t at = 0; (at = json.find("</", at)) != std::string::npos;) {
    json.replace(at, 2, "<\\/");
  }
  return json;
}

}  // namespace

std::string HtmlResultsPage(const std::vector<Report>& reports,
                            const std::vector<std::string>& labels,
                            const HtmlPageOptions& options) {
  const Report combined =
      reports.size() == 1 ? reports[0] : CombineReports(reports, labels);
  std::string names;
  for (const std::string& l : labels) {
    names += (names.empty() ? "" : ", ") + l;
  }
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
       << "<meta name=\"viewport\" content=\"width=device-width\">"
       << "<title>povbench results: " << HtmlEscape(names) << "</title><style>"
       << kPageStyle
       << "</style></head><body>\n<h1>povbench results: " << HtmlEscape(names)
       << "</h1>\n<p>" << combined.episodes.size()
       << " episodes; made by povbench "
       << HtmlEscape(combined.context.value("povbench_version", "?"))
       << ", commit " << HtmlEscape(combined.context.value("git_commit", "?"))
       << ". Click a column to sort it; click an episode to see its map.</p>\n"
       << "<h2>Comparison</h2>\n"
       << Boxed(WriteTable(LongTable(combined, ComputeColumns::kCpu),
                           TableFormat::kHtml));
  if (!combined.comparisons.empty()) {
    page << PairedTestsIntro(combined, options.adjustment)
         << Boxed(WriteTable(PairedTestsTable(combined, options.adjustment),
                             TableFormat::kHtml));
  }
  page << Figures(combined) << EpisodesSection()
       << "<script type=\"application/json\" id=\"data\">"
       << ScriptSafe(PageData(reports, combined).dump())
       << "</script>\n<script>" << kPageScript << "</script>\n<script>"
       << kPlotScript << "</script>\n</body></html>\n";
  return page.str();
}

}  // namespace povbench
