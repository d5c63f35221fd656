#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace povbench {

// A planner parameter as the planner declares it: name, kind, default,
// allowed range or choices, and a one-line doc. Suites give values by name;
// an unknown name or a value out of range is an error naming it. Built-in
// planners generate theirs from a config table (config_table.h); plugins
// declare theirs through the C ABI.
enum class ParamKind { kNumber, kInteger, kBoolean, kChoice, kList };

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  double default_value = 0.0;  // Number, integer, boolean (0/1).
  double min_value = 0.0;
  double max_value = 0.0;
  // kChoice: the allowed values; kList: the names a list may hold.
  std::vector<std::string> choices;
  std::string doc;
  std::string default_string;  // kChoice, kList.
  // False for parameters added after reports began echoing their planner's
  // parameters: while at their default they stay out of the echo, so the
  // run fingerprints of suites that do not use them do not move.
  bool echo_default = true;

  static ParamSpec Number(std::string name, double value, double lo, double hi,
                          std::string doc);
  static ParamSpec Integer(std::string name, int value, int lo, int hi,
                           std::string doc);
  static ParamSpec Boolean(std::string name, bool value, std::string doc);
  // The first choice is the default.
  static ParamSpec Choice(std::string name, std::vector<std::string> choices,
                          std::string doc);
  // A comma-separated list of names out of `known`.
  static ParamSpec List(std::string name, std::string value,
                        std::vector<std::string> known, std::string doc);
  std::string DefaultText() const;
  std::string RangeText() const;
  // The default as JSON, of the kind's type.
  nlohmann::json DefaultJson() const;
};

// A bad parameter value: the parameter's name and the problem, so that the
// caller who knows the file and the JSON path can place it (InputError).
// what() is "name: problem".
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string name, std::string problem);

  const std::string& name() const { return name_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string name_;
  std::string problem_;
};

// `value` checked against `spec` and normalised to the kind's JSON type
// (number: double, integer: integer, boolean, choice and list: string).
// Throws ParamError naming spec.name.
nlohmann::json CheckParam(const ParamSpec& spec, const nlohmann::json& value);

// The names of a comma-separated list, spaces around them trimmed.
std::vector<std::string> SplitList(const std::string& list);

// Resolved parameter values: every declared parameter has one, of its
// kind's JSON type (CheckParam).
class ParamValues {
 public:
  ParamValues() = default;
  explicit ParamValues(nlohmann::json values) : values_(std::move(values)) {}

  double Number(const std::string& name) const;
  int Integer(const std::string& name) const;
  bool Boolean(const std::string& name) const;
  const std::string& Choice(const std::string& name) const;

  // Every value, by name.
  const nlohmann::json& json() const { return values_; }
  // The values as JSON (for reports and the suite echo).
  nlohmann::json ToJson(const std::vector<ParamSpec>& specs) const;

 private:
  const nlohmann::json& At(const std::string& name) const;

  nlohmann::json values_ = nlohmann::json::object();
};

// Defaults overridden by `given` (a JSON object of name: value). Errors
// are InputErrors naming `file`, `path`.name and the problem.
ParamValues ResolveParams(const std::vector<ParamSpec>& specs,
                          const nlohmann::json& given, const std::string& file,
                          const std::string& path);

// A named variant of a planner type: what a suite entry without a name, or
// a suite made from a bare scenario file, calls it, with its parameters.
// A suite entry of that name and type takes these parameters.
struct VariantSpec {
  std::string name;
  nlohmann::json params = nlohmann::json::object();
  // Whether a suite made from a bare scenario file runs it; the readings of
  // a paper's planner are named for suites without running everywhere.
  bool in_bare_runs = true;
};

}  // namespace povbench
