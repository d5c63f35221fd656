#include "app/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "app/command_spec.h"
#include "app/did_you_mean.h"
#include "common/input_error.h"

namespace povbench {

CliArgs::CliArgs(const CommandSpec& spec, const std::vector<std::string>& argv)
    : command_(spec.name), usage_(spec.usage), options_(spec.options) {
  const std::vector<OptionSpec>& options = options_;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& arg = argv[i];
    if (arg.size() < 3 || arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& o : options) {
      if (o.name == name) {
        spec = &o;
      }
    }
    if (spec == nullptr) {
      std::string known;
      std::vector<std::string> names;
      for (const OptionSpec& o : options) {
        known += (known.empty() ? "--" : ", --") + o.name;
        names.push_back(o.name);
      }
      const std::optional<std::string> meant = NearestName(name, names);
      Fail("--" + name, "unknown option for `povbench " + command_ + "`" +
                            (meant ? "; did you mean --" + *meant + "?" : "") +
                            (known.empty() ? "" : " (known: " + known + ")") +
                            "; see `povbench help " + command_ + "`");
    }
    if (values_.count(name) && !spec->repeatable) {
      Fail("--" + name, "given twice");
    }
    if (!spec->takes_value) {
      if (inline_value) {
        Fail("--" + name, "takes no value");
      }
      values_[name].push_back("");
      continue;
    }
    if (inline_value) {
      values_[name].push_back(*inline_value);
    } else if (i + 1 < argv.size()) {
      values_[name].push_back(argv[++i]);
    } else {
      Fail("--" + name, "needs a value");
    }
  }
}

void CliArgs::FailUsage() const {
  std::string usage;
  for (const std::string& u : usage_) {
    usage += (usage.empty() ? "usage: povbench " : " | povbench ") + u;
  }
  Fail("arguments", usage + "; see `povbench help " + command_ + "`");
}

void CliArgs::FailUsage(const std::string& problem) const {
  Fail("arguments", problem + "; see `povbench help " + command_ + "`");
}

void CliArgs::Fail(const std::string& place, const std::string& problem) const {
  throw InputError("povbench " + command_, place, problem);
}

bool CliArgs::Has(const std::string& name) const {
  return values_.count(name) > 0;
}

std::optional<std::string> CliArgs::Value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    return std::nullopt;
  }
  return it->second.back();
}

std::vector<std::string> CliArgs::Values(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

const OptionSpec& CliArgs::Declared(const std::string& name) const {
  for (const OptionSpec& o : options_) {
    if (o.name == name) {
      return o;
    }
  }
  throw std::logic_error("povbench " + command_ + " declares no --" + name);
}

std::string CliArgs::Get(const std::string& name) const {
  if (const auto v = Value(name)) {
    return *v;
  }
  const OptionSpec& o = Declared(name);
  if (o.default_value.empty()) {
    throw std::logic_error("--" + name + " of povbench " + command_ +
                           " has no declared default");
  }
  return o.default_value;
}

std::vector<std::string> CliArgs::List(const std::string& name) const {
  std::vector<std::string> out;
  std::stringstream in(Value(name).value_or(""));
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) {
      out.push_back(item);
    }
  }
  return out;
}

int CliArgs::ParseInt(const std::string& name, const std::string& v) const {
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || x < -1000000000 ||
      x > 1000000000) {
    Fail("--" + name, "expected an integer, got \"" + v + "\"");
  }
  return static_cast<int>(x);
}

int CliArgs::GetInt(const std::string& name) const {
  return ParseInt(name, Get(name));
}

double CliArgs::GetNumber(const std::string& name) const {
  const std::string v = Get(name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) {
    Fail("--" + name, "\"" + v + "\" is not a number");
  }
  return x;
}

std::optional<int> CliArgs::Int(const std::string& name) const {
  const auto v = Value(name);
  if (!v) {
    return std::nullopt;
  }
  return ParseInt(name, *v);
}

std::vector<double> CliArgs::Numbers(const std::string& name,
                                     size_t count) const {
  const auto v = Value(name);
  if (!v) {
    Fail("--" + name, "is required");
  }
  std::vector<double> out;
  std::stringstream in(*v);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) {
      Fail("--" + name, "\"" + item + "\" is not a number");
    }
    out.push_back(x);
  }
  if (out.size() != count) {
    Fail("--" + name, "expected " + std::to_string(count) +
                          " comma-separated numbers, got \"" + *v + "\"");
  }
  return out;
}

}  // namespace povbench
