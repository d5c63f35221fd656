#include <filesystem>
#include <iostream>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/table_options.h"
#include "report/table.h"

namespace povbench {

int RunTableCommand(const std::vector<std::string>& argv) {
  const CliArgs args("table", argv, {{"format"}, {"layout"}, {"labels"}});
  if (args.positional().empty()) {
    args.Fail("arguments",
              "usage: povbench table R.json... [--format md|csv|latex] "
              "[--layout long|wide]");
  }
  const TableFormat format = ParseTableFormat(args.ValueOr("format", "md"));
  const TableLayout layout = ParseTableLayout(args.ValueOr("layout", "long"));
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
  const Report report =
      reports.size() == 1 ? reports[0] : CombineReports(reports, labels);
  std::cout << FormatTables(report, format, layout);
  return 0;
}

}  // namespace povbench
