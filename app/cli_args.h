#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace povbench {

// The command line of one povbench command: positional arguments and
// `--name value` / `--name=value` options and `--flag`s, checked against
// the options the command declares. Errors are InputErrors naming the
// option, so main() prints one line and exits 2.
// An option as a command declares it (app/command_spec.h): what parsing
// accepts and what help prints.
struct OptionSpec {
  std::string name;  // Without the dashes.
  bool takes_value = true;
  bool repeatable = false;
  std::string value_name;  // In help: `--out R.json`.
  // The value parsing takes when the option is absent (CliArgs::Get), and
  // help shows; empty: no default (the command decides, and says so in
  // default_text).
  std::string default_value;
  // In help: "(default: ...)" instead of default_value, for a default
  // that is not a plain value ("every core"); empty: default_value.
  std::string default_text;
  std::string help;  // What it does, one sentence or two.
};

struct CommandSpec;

class CliArgs {
 public:
  // Parses `argv` against the command's declaration: its options (and
  // their defaults) and its usage, which usage errors quote.
  CliArgs(const CommandSpec& spec, const std::vector<std::string>& argv);

  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(const std::string& name) const;
  // The value given (the last, for a repeatable option), or nullopt.
  std::optional<std::string> Value(const std::string& name) const;
  std::vector<std::string> Values(const std::string& name) const;
  // The value given, else the declared default_value: defaults live in the
  // declaration only. Throws std::logic_error for an option the command
  // does not declare or one without a default (a programming error).
  std::string Get(const std::string& name) const;
  // Get() as an integer; a value that is not one is a usage error.
  int GetInt(const std::string& name) const;
  // The value given as an integer, or nullopt.
  std::optional<int> Int(const std::string& name) const;
  // Get() as a finite number; anything else is a usage error.
  double GetNumber(const std::string& name) const;
  // The value as a comma-separated list (empty items dropped); empty when
  // the option is absent.
  std::vector<std::string> List(const std::string& name) const;
  // The value as a comma-separated list of numbers of the given count.
  std::vector<double> Numbers(const std::string& name, size_t count) const;

  [[noreturn]] void Fail(const std::string& place,
                         const std::string& problem) const;
  // A usage error (missing arguments, a wrong form): the declared usage,
  // then where the help is.
  [[noreturn]] void FailUsage() const;
  // The same after a problem of its own ("unknown render \"x\"").
  [[noreturn]] void FailUsage(const std::string& problem) const;

 private:
  const OptionSpec& Declared(const std::string& name) const;
  int ParseInt(const std::string& name, const std::string& text) const;

  std::string command_;
  std::vector<std::string> usage_;
  std::vector<OptionSpec> options_;
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace povbench
