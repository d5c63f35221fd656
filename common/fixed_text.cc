#include "common/fixed_text.h"

#include <sstream>

namespace povbench {

std::string Fixed(double x, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << x;
  return out.str();
}

}  // namespace povbench
