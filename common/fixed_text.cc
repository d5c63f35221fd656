#include "common/fixed_text.h"

#include <cstring>
#include <sstream>

namespace povbench {

std::string Fixed(double x, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << x;
  return out.str();
}

std::string Rounded(double x, int significant) {
  std::ostringstream out;
  out.precision(significant);
  out << x;  // %g: the shortest of fixed and scientific, no trailing zeros.
  return out.str();
}

std::string_view Trim(std::string_view s) {
  const auto space = [](char c) {
    return std::strchr(" \t\r\n", c) != nullptr;
  };
  while (!s.empty() && space(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && space(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

}  // namespace povbench
