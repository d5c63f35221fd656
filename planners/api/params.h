#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace povbench {

// A planner parameter as the planner declares it: name, kind, default,
// allowed range or choices, and a one-line doc. Suites give values by name;
// an unknown name or a value out of range is an error naming it.
enum class ParamKind { kNumber, kInteger, kBoolean, kChoice };

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  double default_value = 0.0;  // Number, integer, boolean (0/1).
  double min_value = 0.0;
  double max_value = 0.0;
  std::vector<std::string> choices;  // kChoice; the first is the default.
  std::string doc;

  static ParamSpec Number(std::string name, double value, double lo, double hi,
                          std::string doc);
  static ParamSpec Integer(std::string name, int value, int lo, int hi,
                           std::string doc);
  static ParamSpec Boolean(std::string name, bool value, std::string doc);
  static ParamSpec Choice(std::string name, std::vector<std::string> choices,
                          std::string doc);
  std::string DefaultText() const;
  std::string RangeText() const;
};

// Resolved parameter values: every declared parameter has one.
class ParamValues {
 public:
  double Number(const std::string& name) const;
  int Integer(const std::string& name) const;
  bool Boolean(const std::string& name) const;
  const std::string& Choice(const std::string& name) const;

  void SetNumber(const std::string& name, double value);
  void SetChoice(const std::string& name, std::string value);
  // The values as JSON (for reports and the suite echo).
  nlohmann::json ToJson(const std::vector<ParamSpec>& specs) const;

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

// Defaults overridden by `given` (a JSON object of name: value). Errors
// are InputErrors naming `file`, `path`.name and the problem.
ParamValues ResolveParams(const std::vector<ParamSpec>& specs,
                          const nlohmann::json& given, const std::string& file,
                          const std::string& path);

}  // namespace povbench
