#include "planners/api/params.h"

#include <cmath>
#include <sstream>

#include "common/fixed_text.h"
#include "common/input_error.h"

namespace povbench {

namespace {

std::string Format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string Joined(const std::vector<std::string>& names,
                   const std::string& separator) {
  std::string text;
  for (const std::string& n : names) {
    text += (text.empty() ? "" : separator) + n;
  }
  return text;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  for (const std::string& n : names) {
    if (n == name) {
      return true;
    }
  }
  return false;
}

nlohmann::json CheckList(const ParamSpec& spec, const nlohmann::json& v) {
  if (!v.is_string()) {
    throw ParamError(
        spec.name, "expected a comma-separated list of names, got " + v.dump());
  }
  const std::vector<std::string> names = SplitList(v.get<std::string>());
  if (names.empty()) {
    throw ParamError(spec.name, "expected at least one name");
  }
  for (const std::string& n : names) {
    if (!Contains(spec.choices, n)) {
      throw ParamError(spec.name, "unknown name \"" + n + "\" (known: " +
                                      Joined(spec.choices, ", ") + ")");
    }
  }
  return v;
}

nlohmann::json CheckNumber(const ParamSpec& spec, const nlohmann::json& v) {
  if (!v.is_number()) {
    throw ParamError(spec.name, "expected a number, got " + v.dump());
  }
  const double x = v.get<double>();
  if (spec.kind == ParamKind::kInteger && x != std::floor(x)) {
    throw ParamError(spec.name, "expected an integer, got " + v.dump());
  }
  if (!(x >= spec.min_value && x <= spec.max_value)) {
    throw ParamError(spec.name,
                     "value " + Rounded(x) + " is outside " + spec.RangeText());
  }
  if (spec.kind == ParamKind::kInteger) {
    return static_cast<int>(std::lround(x));
  }
  return x;
}

}  // namespace

ParamSpec ParamSpec::Number(std::string name, double value, double lo,
                            double hi, std::string doc) {
  return {std::move(name), ParamKind::kNumber, value, lo, hi, {},
          std::move(doc)};
}

ParamSpec ParamSpec::Integer(std::string name, int value, int lo, int hi,
                             std::string doc) {
  return {std::move(name),
          ParamKind::kInteger,
          static_cast<double>(value),
          static_cast<double>(lo),
          static_cast<double>(hi),
          {},
          std::move(doc)};
}

ParamSpec ParamSpec::Boolean(std::string name, bool value, std::string doc) {
  return {std::move(name), ParamKind::kBoolean, value ? 1.0 : 0.0, 0.0, 1.0, {},
          std::move(doc)};
}

ParamSpec ParamSpec::Choice(std::string name, std::vector<std::string> choices,
                            std::string doc) {
  std::string first = choices.empty() ? "" : choices.front();
  return {
      std::move(name), ParamKind::kChoice, 0.0, 0.0, 0.0, std::move(choices),
      std::move(doc),  std::move(first)};
}

ParamSpec ParamSpec::List(std::string name, std::string value,
                          std::vector<std::string> known, std::string doc) {
  return {std::move(name), ParamKind::kList, 0.0, 0.0, 0.0, std::move(known),
          std::move(doc),  std::move(value)};
}

std::string ParamSpec::DefaultText() const {
  switch (kind) {
    case ParamKind::kBoolean:
      return default_value != 0.0 ? "true" : "false";
    case ParamKind::kChoice:
    case ParamKind::kList:
      return default_string;
    default:
      return Format(default_value);
  }
}

std::string ParamSpec::RangeText() const {
  switch (kind) {
    case ParamKind::kBoolean:
      return "true|false";
    case ParamKind::kChoice:
      return Joined(choices, "|");
    case ParamKind::kList:
      return "comma-separated, of " + Joined(choices, "|");
    default: {
      // Built piecewise: "[" + string trips a GCC 12 -Wrestrict false alarm.
      std::string text(1, '[');
      text += Format(min_value);
      text += ", ";
      text += Format(max_value);
      text += ']';
      return text;
    }
  }
}

nlohmann::json ParamSpec::DefaultJson() const {
  switch (kind) {
    case ParamKind::kNumber:
      return default_value;
    case ParamKind::kInteger:
      return static_cast<int>(std::lround(default_value));
    case ParamKind::kBoolean:
      return default_value != 0.0;
    default:
      return default_string;
  }
}

ParamError::ParamError(std::string name, std::string problem)
    : std::invalid_argument(name + ": " + problem),
      name_(std::move(name)),
      problem_(std::move(problem)) {}

nlohmann::json CheckParam(const ParamSpec& spec, const nlohmann::json& v) {
  switch (spec.kind) {
    case ParamKind::kBoolean:
      if (!v.is_boolean()) {
        throw ParamError(spec.name, "expected true or false");
      }
      return v;
    case ParamKind::kChoice:
      if (!v.is_string() || !Contains(spec.choices, v.get<std::string>())) {
        throw ParamError(spec.name, "expected one of " + spec.RangeText() +
                                        ", got " + v.dump());
      }
      return v;
    case ParamKind::kList:
      return CheckList(spec, v);
    default:
      return CheckNumber(spec, v);
  }
}

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const size_t first = item.find_first_not_of(' ');
    const size_t last = item.find_last_not_of(' ');
    out.push_back(
        first == std::string::npos ? "" : item.substr(first, last - first + 1));
  }
  return out;
}

const nlohmann::json& ParamValues::At(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    throw std::logic_error("undeclared parameter " + name);
  }
  return *it;
}

double ParamValues::Number(const std::string& name) const {
  const nlohmann::json& v = At(name);
  return v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>();
}

int ParamValues::Integer(const std::string& name) const {
  return static_cast<int>(std::lround(Number(name)));
}

bool ParamValues::Boolean(const std::string& name) const {
  return Number(name) != 0.0;
}

const std::string& ParamValues::Choice(const std::string& name) const {
  return At(name).get_ref<const std::string&>();
}

nlohmann::json ParamValues::ToJson(const std::vector<ParamSpec>& specs) const {
  nlohmann::json out = nlohmann::json::object();
  for (const ParamSpec& s : specs) {
    const nlohmann::json& v = At(s.name);
    if (s.echo_default || v != s.DefaultJson()) {
      out[s.name] = v;
    }
  }
  return out;
}

ParamValues ResolveParams(const std::vector<ParamSpec>& specs,
                          const nlohmann::json& given, const std::string& file,
                          const std::string& path) {
  nlohmann::json values = nlohmann::json::object();
  for (const ParamSpec& s : specs) {
    values[s.name] = s.DefaultJson();
  }
  if (given.is_null()) {
    return ParamValues(std::move(values));
  }
  if (!given.is_object()) {
    throw InputError(file, path, "parameters must be an object");
  }
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string place = path + "." + it.key();
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& s : specs) {
      if (s.name == it.key()) {
        spec = &s;
      }
    }
    if (spec == nullptr) {
      std::vector<std::string> known;
      for (const ParamSpec& s : specs) {
        known.push_back(s.name);
      }
      throw InputError(file, place,
                       "unknown parameter \"" + it.key() + "\" (known: " +
                           (known.empty() ? "none" : Joined(known, ", ")) +
                           ")");
    }
    try {
      values[spec->name] = CheckParam(*spec, it.value());
    } catch (const ParamError& e) {
      throw InputError(file, place, e.problem());
    }
  }
  return ParamValues(std::move(values));
}

}  // namespace povbench
