#include "planners/registry/plugin_metadata.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>
#include <string_view>

#include "common/input_error.h"
#include "common/utf8.h"

namespace povbench {

namespace {

// What a string of the list must be; nullopt when it is fine.
std::optional<std::string> StringProblem(const char* s, bool required,
                                         size_t max_bytes) {
  if (s == nullptr) {
    return required ? std::optional<std::string>("is NULL") : std::nullopt;
  }
  // Bounded scan: a string without its terminator must not run away.
  const size_t n = strnlen(s, max_bytes + 1);
  if (n > max_bytes) {
    return "is longer than " + std::to_string(max_bytes) + " bytes";
  }
  const std::string_view text(s, n);
  if (required && text.empty()) {
    return "is empty";
  }
  if (!IsValidUtf8(text)) {
    return "is not valid UTF-8";
  }
  if (SanitizedUtf8(text) != text) {
    return "holds control characters";
  }
  return std::nullopt;
}

class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  void Planner(const PovbenchPlannerInfo& p, size_t i) {
    where_ = "planner " + std::to_string(i);
    String("type", p.type, true, kMaxPluginNameBytes);
    where_ += " (\"" + std::string(p.type) + "\")";
    if (!types_.insert(p.type).second) {
      Fail("type", "is declared twice");
    }
    String("description", p.description, false, kMaxPluginTextBytes);
    if (p.create == nullptr || p.act == nullptr || p.destroy == nullptr) {
      Fail("create/act/destroy", "a function is NULL");
    }
    if (p.param_count > kMaxPluginParams) {
      Fail("param_count", std::to_string(p.param_count) +
                              " parameters, more than the limit of " +
                              std::to_string(kMaxPluginParams));
    }
    if (p.param_count > 0 && p.params == nullptr) {
      Fail("params", "the list is NULL for " + std::to_string(p.param_count) +
                         " parameters");
    }
    std::set<std::string> names;
    for (size_t k = 0; k < p.param_count; ++k) {
      Param(p.params[k], k, &names);
    }
  }

 private:
  void Param(const PovbenchParam& q, size_t k, std::set<std::string>* names) {
    const std::string field = "params[" + std::to_string(k) + "]";
    String(field + ".name", q.name, true, kMaxPluginNameBytes);
    const std::string named = field + " (\"" + q.name + "\")";
    if (!names->insert(q.name).second) {
      Fail(named + ".name", "is declared twice");
    }
    String(named + ".doc", q.doc, false, kMaxPluginTextBytes);
    for (const auto& [key, x] : {std::pair{"default_value", q.default_value},
                                 {"min_value", q.min_value},
                                 {"max_value", q.max_value}}) {
      if (!std::isfinite(x)) {
        Fail(named + "." + key, "is not finite");
      }
    }
    if (!(q.min_value <= q.default_value && q.default_value <= q.max_value)) {
      Fail(named, "needs min <= default <= max (min " + Text(q.min_value) +
                      ", default " + Text(q.default_value) + ", max " +
                      Text(q.max_value) + ")");
    }
  }

  void String(const std::string& field, const char* s, bool required,
              size_t max_bytes) const {
    if (const auto problem = StringProblem(s, required, max_bytes)) {
      Fail(field, *problem);
    }
  }

  static std::string Text(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", x);
    return buffer;
  }

  [[noreturn]] void Fail(const std::string& field,
                         const std::string& problem) const {
    throw InputError(path_, "povbench_plugin_planners",
                     where_ + ": " + field + " " + problem);
  }

  const std::string& path_;
  std::string where_;
  std::set<std::string> types_;
};

}  // namespace

void CheckPluginMetadata(const PovbenchPlannerInfo* infos, size_t count,
                         const std::string& path) {
  if (count > kMaxPluginPlanners) {
    throw InputError(path, "povbench_plugin_planners",
                     "claims " + std::to_string(count) +
                         " planners, more than the limit of " +
                         std::to_string(kMaxPluginPlanners));
  }
  if (count > 0 && infos == nullptr) {
    throw InputError(
        path, "povbench_plugin_planners",
        "returned no list (NULL) for " + std::to_string(count) + " planners");
  }
  Checker checker(path);
  for (size_t i = 0; i < count; ++i) {
    checker.Planner(infos[i], i);
  }
}

}  // namespace povbench
