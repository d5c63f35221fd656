#include "planners/api/params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/input_error.h"

namespace povbench {

namespace {

std::string Format(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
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
  return {std::move(name),    ParamKind::kChoice, 0.0, 0.0, 0.0,
          std::move(choices), std::move(doc)};
}

std::string ParamSpec::DefaultText() const {
  switch (kind) {
    case ParamKind::kBoolean:
      return default_value != 0.0 ? "true" : "false";
    case ParamKind::kChoice:
      return choices.empty() ? "" : choices.front();
    default:
      return Format(default_value);
  }
}

std::string ParamSpec::RangeText() const {
  switch (kind) {
    case ParamKind::kBoolean:
      return "true|false";
    case ParamKind::kChoice: {
      std::string text;
      for (const std::string& c : choices) {
        text += (text.empty() ? "" : "|") + c;
      }
      return text;
    }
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

double ParamValues::Number(const std::string& name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end()) {
    throw std::logic_error("undeclared parameter " + name);
  }
  return it->second;
}

int ParamValues::Integer(const std::string& name) const {
  return static_cast<int>(std::lround(Number(name)));
}

bool ParamValues::Boolean(const std::string& name) const {
  return Number(name) != 0.0;
}

const std::string& ParamValues::Choice(const std::string& name) const {
  const auto it = choices_.find(name);
  if (it == choices_.end()) {
    throw std::logic_error("undeclared parameter " + name);
  }
  return it->second;
}

void ParamValues::SetNumber(const std::string& name, double value) {
  numbers_[name] = value;
}

void ParamValues::SetChoice(const std::string& name, std::string value) {
  choices_[name] = std::move(value);
}

nlohmann::json ParamValues::ToJson(const std::vector<ParamSpec>& specs) const {
  nlohmann::json out = nlohmann::json::object();
  for (const ParamSpec& s : specs) {
    switch (s.kind) {
      case ParamKind::kNumber:
        out[s.name] = Number(s.name);
        break;
      case ParamKind::kInteger:
        out[s.name] = Integer(s.name);
        break;
      case ParamKind::kBoolean:
        out[s.name] = Boolean(s.name);
        break;
      case ParamKind::kChoice:
        out[s.name] = Choice(s.name);
        break;
    }
  }
  return out;
}

ParamValues ResolveParams(const std::vector<ParamSpec>& specs,
                          const nlohmann::json& given, const std::string& file,
                          const std::string& path) {
  ParamValues values;
  for (const ParamSpec& s : specs) {
    if (s.kind == ParamKind::kChoice) {
      values.SetChoice(s.name, s.choices.empty() ? "" : s.choices.front());
    } else {
      values.SetNumber(s.name, s.default_value);
    }
  }
  if (given.is_null()) {
    return values;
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
      std::string known;
      for (const ParamSpec& s : specs) {
        known += (known.empty() ? "" : ", ") + s.name;
      }
      throw InputError(file, place,
                       "unknown parameter \"" + it.key() + "\" (known: " +
                           (known.empty() ? "none" : known) + ")");
    }
    const nlohmann::json& v = it.value();
    switch (spec->kind) {
      case ParamKind::kBoolean:
        if (!v.is_boolean()) {
          throw InputError(file, place, "expected true or false");
        }
        values.SetNumber(spec->name, v.get<bool>() ? 1.0 : 0.0);
        break;
      case ParamKind::kChoice: {
        const std::string choice = v.is_string() ? v.get<std::string>() : "";
        bool ok = false;
        for (const std::string& c : spec->choices) {
          ok = ok || c == choice;
        }
        if (!ok) {
          throw InputError(
              file, place,
              "expected one of " + spec->RangeText() + ", got " + v.dump());
        }
        values.SetChoice(spec->name, choice);
        break;
      }
      case ParamKind::kNumber:
      case ParamKind::kInteger: {
        if (!v.is_number()) {
          throw InputError(file, place, "expected a number, got " + v.dump());
        }
        const double x = v.get<double>();
        if (spec->kind == ParamKind::kInteger && x != std::floor(x)) {
          throw InputError(file, place, "expected an integer, got " + v.dump());
        }
        if (!(x >= spec->min_value && x <= spec->max_value)) {
          throw InputError(
              file, place,
              "value " + v.dump() + " is outside " + spec->RangeText());
        }
        values.SetNumber(spec->name, x);
        break;
      }
    }
  }
  return values;
}

}  // namespace povbench
