#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace povbench {

// A scenario document with one top-level key a line and one obstacle or
// pair a line, so that imported files read (and diff) well.
std::string FormatScenario(const nlohmann::ordered_json& scenario);

}  // namespace povbench
