#pragma once

#include <string>
#include <string_view>

namespace povbench {

// `x` with exactly `digits` decimals ("0.705"), for tables and gate checks.
std::string Fixed(double x, int digits);

// `x` for people: at most `significant` significant digits, no trailing
// zeros ("0.5", "20", "52.8" for 52.800000000000004, "1e-07").
std::string Rounded(double x, int significant = 6);

// `s` without leading and trailing white space (space, tab, CR, LF).
std::string_view Trim(std::string_view s);

}  // namespace povbench
