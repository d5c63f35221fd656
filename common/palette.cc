#include "common/palette.h"

#include <cstdio>

namespace povbench {

std::string HexColour(const Rgb& c) {
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

}  // namespace povbench
