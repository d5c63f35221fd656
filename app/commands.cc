#include "app/commands.h"

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>

#include "app/did_you_mean.h"
#include "common/input_error.h"

namespace povbench {

namespace {

struct Command {
  std::function<int(const std::vector<std::string>&)> run;
  std::function<const CommandSpec&()> spec;
};

// Every command: its function and its declaration (usage, options, help).
const std::map<std::string, Command>& Commands() {
  static const std::map<std::string, Command> commands = {
      {"export", {RunExportCommand, ExportCommandSpec}},
      {"gate", {RunGateCommand, GateCommandSpec}},
      {"html", {RunHtmlCommand, HtmlCommandSpec}},
      {"import", {RunImportCommand, ImportCommandSpec}},
      {"import-barn", {RunImportBarnCommand, ImportBarnCommandSpec}},
      {"merge", {RunMergeCommand, MergeCommandSpec}},
      {"planners", {RunPlannersCommand, PlannersCommandSpec}},
      {"power", {RunPowerCommand, PowerCommandSpec}},
      {"render", {RunRenderCommand, RenderCommandSpec}},
      {"run", {RunRunCommand, RunCommandSpec}},
      {"table", {RunTableCommand, TableCommandSpec}},
      {"view", {RunViewCommand, ViewCommandSpec}},
  };
  return commands;
}

void PrintUsage(std::ostream& out) {
  out << "usage: povbench [RUN OPTIONS]      the paper suite\n"
         "       povbench COMMAND [ARGS...]\n"
         "       povbench help [COMMAND]     this help, or a command's\n\n"
         "With no command, povbench runs the paper suite "
         "(scenarios/suites/paper.json,\nfound beside the binary's "
         "installation or repository), writes\nreports/latest.json and "
         "prints the table; it takes run's options.\n\ncommands:\n";
  // The summaries start one column after the longest command's name.
  size_t column = 0;
  for (const auto& [name, command] : Commands()) {
    column = std::max(column, name.size() + 4);
  }
  for (const auto& [name, command] : Commands()) {
    out << "  " << name << std::string(column - 2 - name.size(), ' ')
        << Wrap(command.spec().summary, column) << "\n";
  }
  out << "\n`povbench help COMMAND` or `povbench COMMAND --help` lists a "
         "command's\noptions with their defaults. Exit status: 0 done, 1 a "
         "gate failed,\n2 bad input or usage, 3 an internal error, 130 "
         "interrupted.\n";
}

const Command& FindCommand(const std::string& name) {
  const auto it = Commands().find(name);
  if (it == Commands().end()) {
    std::string known;
    for (const auto& [n, c] : Commands()) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw InputError("povbench", name,
                     "unknown command" + DidYouMean(name, CommandNames()) +
                         " (known: " + known + "; see `povbench help`)");
  }
  return it->second;
}

// `povbench help [COMMAND]`.
int RunHelp(const std::vector<std::string>& args) {
  if (args.size() > 2) {
    throw InputError("povbench help", "arguments",
                     "usage: povbench help [COMMAND]");
  }
  if (args.size() == 1) {
    PrintUsage(std::cout);
  } else {
    std::cout << FormatCommandHelp(FindCommand(args[1]).spec());
  }
  return 0;
}

}  // namespace

std::vector<std::string> CommandNames() {
  std::vector<std::string> names;
  for (const auto& [name, command] : Commands()) {
    names.push_back(name);
  }
  return names;
}

const CommandSpec* FindCommandSpec(const std::string& name) {
  const auto it = Commands().find(name);
  return it == Commands().end() ? nullptr : &it->second.spec();
}

int RunCommand(const std::vector<std::string>& args) {
  if (!args.empty() && args[0] == "help") {
    return RunHelp(args);
  }
  if (args.empty() || args[0].rfind("--", 0) == 0 || args[0] == "-h") {
    // No command: the main job (options, if any, are run's).
    if (AsksForHelp(args)) {
      PrintUsage(std::cout);
      return 0;
    }
    return RunMainJob(args);
  }
  const Command& command = FindCommand(args[0]);
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (AsksForHelp(rest)) {
    std::cout << FormatCommandHelp(command.spec());
    return 0;
  }
  return command.run(rest);
}

}  // namespace povbench
