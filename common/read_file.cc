#include "common/read_file.h"

#include <filesystem>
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

std::string ReadRegularFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path, "", "no such file");
  }
  return ReadFile(path);
}

}  // namespace povbench
