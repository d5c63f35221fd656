#pragma once

#include <string>

namespace povbench {

// `x` with exactly `digits` decimals ("0.705"), for tables and gate checks.
std::string Fixed(double x, int digits);

}  // namespace povbench
