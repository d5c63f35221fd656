#pragma once

#include <string>
#include <vector>

#include "app/cli_args.h"

namespace povbench {

// What a command is, in one place: its name, usage, one-line summary, the
// options it accepts and what they mean. Parsing (CliArgs) and help
// (`povbench help COMMAND`, `COMMAND --help`) both come from it, so an
// option cannot be accepted without being documented, nor the reverse.
// A new command declares one (app/commands.h) and adds a line to the table
// of app/commands.cc.
struct CommandSpec {
  std::string name;
  // The usage lines after "povbench ", one per form of the command.
  std::vector<std::string> usage;
  std::string summary;  // One line, for `povbench help`.
  std::string details;  // Paragraphs after the options (may be empty).
  std::vector<OptionSpec> options;
};

// `povbench help COMMAND`: usage, summary, every option with its value,
// default and meaning, then the details.
std::string FormatCommandHelp(const CommandSpec& spec);

// The words of `text` wrapped at 79 columns, continuation lines indented
// by `indent` (the first line starts at column `indent` too: the caller
// has written what precedes it).
std::string Wrap(const std::string& text, size_t indent);

// True when argv asks for help (`--help` or `-h` anywhere).
bool AsksForHelp(const std::vector<std::string>& argv);

}  // namespace povbench
