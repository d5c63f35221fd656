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
  std::string value_name;    // In help: `--out R.json`.
  std::string default_text;  // In help: "(default: ...)"; empty: none.
  std::string help;          // What it does, one sentence or two.
};

struct CommandSpec;

class CliArgs {
 public:
  CliArgs(const std::string& command, const std::vector<std::string>& argv,
          const std::vector<OptionSpec>& options);
  // The options of the command's declaration; usage errors point at
  // `povbench help NAME`.
  CliArgs(const CommandSpec& spec, const std::vector<std::string>& argv);

  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(const std::string& name) const;
  std::optional<std::string> Value(const std::string& name) const;
  std::vector<std::string> Values(const std::string& name) const;
  std::string ValueOr(const std::string& name, std::string fallback) const;
  int IntOr(const std::string& name, int fallback) const;
  // The value as a comma-separated list (empty items dropped); empty when
  // the option is absent.
  std::vector<std::string> List(const std::string& name) const;
  // The value as a comma-separated list of numbers of the given count.
  std::vector<double> Numbers(const std::string& name, size_t count) const;

  [[noreturn]] void Fail(const std::string& place,
                         const std::string& problem) const;
  // A usage error (missing arguments, a wrong form): the problem, then
  // where the help is.
  [[noreturn]] void FailUsage(const std::string& problem) const;

 private:
  std::string command_;
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_;
};

}  // namespace povbench
