#include "report/table.h"

#include <map>
#include <set>

#include "report/comparison_tables.h"
#include "report/completeness.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

// What the paired tests are, said above them where the format has prose.
std::string PairedTestsIntro(const Report& report, TableFormat format) {
  const bool repeats = ComparesRepeats(report);
  if (format == TableFormat::kHtml) {
    return "<h2>Paired tests</h2>\n<p>McNemar's exact test on success, "
           "Wilcoxon's signed-rank test on path length over the pairs both "
           "completed" +
           std::string(repeats ? "; with repeats the tests of record are the "
                                 "paired sign-flip permutation tests on "
                                 "per-pair success probabilities and on "
                                 "per-pair mean path lengths (last columns)"
                               : "") +
           ".</p>\n";
  }
  if (format != TableFormat::kMarkdown) {
    return "";
  }
  std::string intro =
      "Paired tests (McNemar exact on success, Wilcoxon signed-rank on "
      "path length over the pairs both completed):\n\n";
  if (repeats) {
    intro +=
        "With repeats, McNemar and Wilcoxon count trials, which are not "
        "independent; the tests of record are the paired sign-flip "
        "permutation tests on the pairs (last columns): on per-pair "
        "success probabilities, and on per-pair mean path lengths over "
        "the trials each completed (the pairs both completed at least "
        "once): the mean difference over the pairs (their number), and "
        "p.\n\n";
  }
  return intro;
}

// Above the tables of a report that misses episodes, where the format has
// prose (CSV's cells say "n of N" themselves).
std::string PartialMark(const Report& report, TableFormat format) {
  const std::string note = PartialNote(CompletenessOf(report));
  if (note.empty()) {
    return "";
  }
  switch (format) {
    case TableFormat::kMarkdown:
      return "> **" + note + "**\n\n";
    case TableFormat::kLatex:
      return "% " + note + "\n";
    case TableFormat::kHtml:
      return "<p class=\"partial\"><strong>" + HtmlEscape(note) +
             "</strong></p>\n";
    case TableFormat::kCsv:
      return "";
  }
  return "";
}

}  // namespace

std::string FormatTables(const Report& report, TableFormat format,
                         TableLayout layout, ComputeColumns compute) {
  std::string out =
      PartialMark(report, format) + WriteTable(layout == TableLayout::kLong
                                                   ? LongTable(report, compute)
                                                   : WideTable(report),
                                               format);
  if (!report.comparisons.empty()) {
    out += "\n" + PairedTestsIntro(report, format) +
           WriteTable(PairedTestsTable(report), format);
  }
  return out;
}

Report CombineReports(const std::vector<Report>& reports,
                      const std::vector<std::string>& labels) {
  std::map<std::string, int> seen;
  for (const Report& r : reports) {
    std::set<std::string> mine;
    for (const EpisodeResult& e : r.episodes)
      mine.insert(e.planner);
    for (const std::string& p : mine)
      ++seen[p];
  }
  Report out;
  if (!reports.empty()) {
    out.context = reports.front().context;
    out.context.erase("order");
  }
  for (size_t i = 0; i < reports.size(); ++i) {
    for (EpisodeResult e : reports[i].episodes) {
      if (seen[e.planner] > 1) {
        e.planner += "@" + labels[i];
      }
      out.episodes.push_back(std::move(e));
    }
  }
  Summarize(&out);
  return out;
}

}  // namespace povbench
