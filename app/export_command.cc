#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/barn_export.h"
#include "report/report.h"

namespace povbench {

const CommandSpec& ExportCommandSpec() {
  static const CommandSpec spec{
      .name = "export",
      .usage = {"export --barn R.json [--planner P] [--out results.txt]"},
      .summary =
          "a report of BARN worlds as the lines BARN's report_test.py reads "
          "(world succeeded collided timeout time metric) and its summary "
          "line",
      .details =
          "The summary averages per world, then over worlds, as "
          "report_test.py does (docs/studies.md).",
      .options = {
          {.name = "barn",
           .value_name = "R.json",
           .help = "the report to export (required)"},
          {.name = "planner",
           .value_name = "P",
           .default_text = "every planner of the report",
           .help = "the planner whose episodes to export"},
          {.name = "out",
           .value_name = "results.txt",
           .default_text = "stdout",
           .help = "write the lines to a file (needs one planner)"},
      }};
  return spec;
}

int RunExportCommand(const std::vector<std::string>& argv) {
  const CliArgs args(ExportCommandSpec(), argv);
  const auto file = args.Value("barn");
  if (!file || !args.positional().empty()) {
    args.FailUsage();
  }
  const Report report = ReadReport(*file);
  std::vector<std::string> planners;
  if (const auto p = args.Value("planner")) {
    planners.push_back(*p);
  } else {
    std::set<std::string> seen;
    for (const EpisodeResult& e : report.episodes) {
      if (seen.insert(e.planner).second) {
        planners.push_back(e.planner);
      }
    }
  }
  if (args.Has("out") && planners.size() != 1) {
    args.Fail("--planner",
              "the report has several planners: name the one to write");
  }
  std::string text;
  for (const std::string& planner : planners) {
    const std::vector<BarnLine> lines = BarnLines(report, planner, *file);
    for (const BarnLine& line : lines) {
      text += FormatBarnLine(line) + "\n";
    }
    const std::string summary = FormatBarnSummary(SummarizeBarn(lines));
    std::cout << (planners.size() > 1 ? planner + ": " : "") << summary << "\n";
  }
  if (const auto out = args.Value("out")) {
    WriteFileAtomically(*out, text);
    std::cerr << "wrote " << *out << "\n";
  } else if (planners.size() == 1) {
    std::cout << text;  // After the summary: `tail -n +2` gives the file.
  }
  return 0;
}

}  // namespace povbench
