#include "world/scenario/scenario_format.h"

#include <iterator>

namespace povbench {

namespace {

// One JSON value on one line, with a space after every ':' and ',' like the
// hand-written scenarios.
std::string Inline(const nlohmann::ordered_json& j) {
  std::string out;
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      out += (out.empty() ? "" : ", ") + nlohmann::json(it.key()).dump() +
             ": " + Inline(it.value());
    }
    return "{" + out + "}";
  }
  if (j.is_array()) {
    for (const auto& v : j) {
      out += (out.empty() ? "" : ", ") + Inline(v);
    }
    return "[" + out + "]";
  }
  return j.dump();
}

}  // namespace

std::string FormatScenario(const nlohmann::ordered_json& scenario) {
  std::string out = "{\n";
  for (auto it = scenario.begin(); it != scenario.end(); ++it) {
    out += "  " + nlohmann::json(it.key()).dump() + ": ";
    const nlohmann::ordered_json& v = it.value();
    if (v.is_array() && !v.empty() && v.front().is_object()) {
      out += "[\n";
      for (size_t i = 0; i < v.size(); ++i) {
        out += "    " + Inline(v[i]) + (i + 1 < v.size() ? ",\n" : "\n");
      }
      out += "  ]";
    } else {
      out += Inline(v);
    }
    out += std::next(it) != scenario.end() ? ",\n" : "\n";
  }
  return out + "}\n";
}

}  // namespace povbench
