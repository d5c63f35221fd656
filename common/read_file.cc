#include "common/read_file.h"

#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace povbench {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, "", "cannot open file");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace povbench
