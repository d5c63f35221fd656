#include "common/read_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace povbench {

std::string ReadFile(const std::string& path, size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) {
    // ENOENT, ELOOP (a symlink loop), EACCES...: the system's words.
    throw InputError(
        path, "",
        "cannot open file" + (error ? ": " + error.message() : std::string()));
  }
  if (fs::is_directory(status)) {
    throw InputError(path, "", "is a directory, not a file");
  }
  if (fs::is_regular_file(status)) {
    const uintmax_t size = fs::file_size(path, error);
    if (!error && size > max_bytes) {
      throw InputError(path, "",
                       "file of " + std::to_string(size >> 20) +
                           " MiB is larger than the limit of " +
                           std::to_string(max_bytes >> 20) + " MiB");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, "", "cannot open file");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string ReadRegularFile(const std::string& path, size_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(path, "", "no such file");
  }
  return ReadFile(path, max_bytes);
}

}  // namespace povbench
