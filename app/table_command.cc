#include <filesystem>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/table_options.h"
#include "povbench/build_info.h"
#include "report/table.h"

namespace povbench {

namespace {

// A report made by code other than this binary's (another code
// fingerprint: engine/provenance.cc) may not be what this code produces.
// Says so on stderr, and above Markdown and LaTeX tables.
void MarkIfStale(const Report& report, const std::string& file,
                 TableFormat format) {
  const std::string theirs = report.context.value("code_fingerprint", "");
  if (theirs == build_info::kCodeFingerprint) {
    return;
  }
  const std::string line =
      "stale: " + file + " was made by code " +
      (theirs.empty() ? std::string("without a fingerprint") : theirs) +
      " (commit " + report.context.value("git_commit", "unknown") +
      "), this binary is code " + build_info::kCodeFingerprint +
      "; scripts/make_results regenerates committed results";
  std::cerr << "povbench: " << line << "\n";
  if (format == TableFormat::kMarkdown) {
    std::cout << "> **" << line << "**\n\n";
  } else if (format == TableFormat::kLatex) {
    std::cout << "% " << line << "\n";
  }
}

}  // namespace

const CommandSpec& TableCommandSpec() {
  static const CommandSpec spec{
      .name = "table",
      .usage = {"table R.json... [--format md|csv|latex] [--layout "
                "long|wide] [--compute cpu|wall|both] [--labels A,B]"},
      .summary =
          "comparison tables of one report, or of several side by "
          "side, with the paired tests",
      .details =
          "A report made by other code than this binary's is marked "
          "stale on stderr and above Markdown and LaTeX tables.",
      .options = {
          {.name = "format",
           .value_name = "md|csv|latex",
           .default_value = "md",
           .help = "Markdown, CSV or LaTeX"},
          {.name = "layout",
           .value_name = "long|wide",
           .default_value = "long",
           .help = "a row per (scenario, planner), or a column per planner"},
          {.name = "compute",
           .value_name = "cpu|wall|both",
           .default_value = "cpu",
           .help = "the compute column's clock: the planner call's thread "
                   "CPU time per action (what the gate compares; a shared "
                   "machine does not inflate it), wall time, or both"},
          {.name = "labels",
           .value_name = "A,B",
           .default_text = "the reports' file names",
           .help = "names of several reports in the table"},
      }};
  return spec;
}

int RunTableCommand(const std::vector<std::string>& argv) {
  const CliArgs args(TableCommandSpec(), argv);
  if (args.positional().empty()) {
    args.FailUsage();
  }
  const TableFormat format = ParseTableFormat(args.Get("format"));
  const TableLayout layout = ParseTableLayout(args.Get("layout"));
  const ComputeColumns compute = ParseComputeColumns(args.Get("compute"));
  std::vector<Report> reports;
  std::vector<std::string> labels;
  const std::vector<std::string> given = args.List("labels");
  for (size_t i = 0; i < args.positional().size(); ++i) {
    reports.push_back(ReadReport(args.positional()[i]));
    MarkIfStale(reports.back(), args.positional()[i], format);
    labels.push_back(
        i < given.size()
            ? given[i]
            : std::filesystem::path(args.positional()[i]).stem().string());
  }
  const Report report =
      reports.size() == 1 ? reports[0] : CombineReports(reports, labels);
  std::cout << FormatTables(report, format, layout, compute);
  return 0;
}

}  // namespace povbench
