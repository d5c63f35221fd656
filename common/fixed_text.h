#pragma once

#include <string>
#include <string_view>

namespace povbench {

// `x` with exactly `digits` decimals ("0.705"), for tables and gate checks.
std::string Fixed(double x, int digits);

// `s` without leading and trailing white space (space, tab, CR, LF).
std::string_view Trim(std::string_view s);

}  // namespace povbench
