#include <filesystem>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "report/html_page.h"
#include "report/report.h"

namespace povbench {

const CommandSpec& HtmlCommandSpec() {
  static const CommandSpec spec{
      .name = "html",
      .usage = {"html R.json... --out results.html [--labels A,B] "
                "[--adjust holm|none]"},
      .summary =
          "one self-contained HTML results page: sortable table, "
          "paired tests, figures, every episode with its map and a "
          "replay",
      .details =
          "The page needs no network (inline SVG and plain JavaScript, no "
          "third-party script) and fits the window: a wide table scrolls "
          "in its box, a wide figure is scaled down. Several reports go "
          "side by side, as in `povbench table`. Figures: success rate and "
          "SPL with their 95 % intervals, box plots of time to goal, path "
          "length and least clearance per scenario and planner. Maps come "
          "from the report's context.scenarios; trajectories from reports "
          "run with --trajectories (else maps show start and goal); "
          "reports/paper.json carries them compact (`trajectory_d2`). The "
          "address results.html#SCENARIO/PAIR/TRIAL/PLANNER opens that "
          "episode. docs/results-page.md says what each part shows.",
      .options = {
          {.name = "out",
           .value_name = "results.html",
           .help = "the page to write (required)"},
          {.name = "labels",
           .value_name = "A,B",
           .default_text = "the reports' file names",
           .help = "names of several reports on the page"},
          {.name = "adjust",
           .value_name = "holm|none",
           .default_value = "holm",
           .help = "the paired tests' p values: Holm-adjusted for "
                   "multiple comparisons (each test's column one family "
                   "over the table), or as computed; the page says which"},
      }};
  return spec;
}

namespace {

PAdjustment ParseAdjustment(const CliArgs& args) {
  const std::string text = args.Get("adjust");
  if (text == "holm") {
    return PAdjustment::kHolm;
  }
  if (text == "none") {
    return PAdjustment::kNone;
  }
  args.Fail("--adjust",
            "unknown adjustment \"" + text + "\" (known: holm, none)");
}

}  // namespace

int RunHtmlCommand(const std::vector<std::string>& argv) {
  const CliArgs args(HtmlCommandSpec(), argv);
  const auto out = args.Value("out");
  if (!out || args.positional().empty()) {
    args.FailUsage();
  }
  const HtmlPageOptions options{.adjustment = ParseAdjustment(args)};
  std::vector<Report> reports;
  std::vector<std::string> labels;
  const std::vector<std::string> given = args.List("labels");
  for (size_t i = 0; i < args.positional().size(); ++i) {
    reports.push_back(ReadReport(args.positional()[i]));
    labels.push_back(
        i < given.size()
            ? given[i]
            : std::filesystem::path(args.positional()[i]).stem().string());
  }
  WriteFileAtomically(*out, HtmlResultsPage(reports, labels, options));
  std::cout << "wrote " << *out << "\n";
  return 0;
}

}  // namespace povbench
