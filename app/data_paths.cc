#include "app/data_paths.h"

#include <filesystem>
#include <optional>
#include <vector>

#include "common/input_error.h"

namespace povbench {

namespace {

// The folder of the running binary (Linux: /proc/self/exe); empty when
// unknown.
std::filesystem::path BinaryFolder() {
  std::error_code error;
  const std::filesystem::path exe =
      std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

// Where one of povbench's own files may be: the current directory, the
// binary's checkout, its installation.
std::vector<std::filesystem::path> Places(const std::string& relative) {
  std::vector<std::filesystem::path> places = {relative};
  const std::filesystem::path bin = BinaryFolder();
  if (!bin.empty()) {
    places.push_back(bin.parent_path() / relative);
    places.push_back(bin.parent_path() / "share" / "povbench" / relative);
  }
  return places;
}

// The first of `places` that is a file, else every place as one line.
std::optional<std::string> FirstFile(
    const std::vector<std::filesystem::path>& places, std::string* looked) {
  for (const std::filesystem::path& p : places) {
    std::error_code error;
    if (std::filesystem::is_regular_file(p, error)) {
      return p.lexically_normal().string();
    }
    const std::filesystem::path shown =
        p.is_absolute() ? p : std::filesystem::absolute(p, error);
    *looked +=
        (looked->empty() ? "" : ", ") + shown.lexically_normal().string();
  }
  return std::nullopt;
}

}  // namespace

std::string DefaultDataPath(const std::string& relative) {
  std::string looked;
  if (std::optional<std::string> found = FirstFile(Places(relative), &looked)) {
    return *found;
  }
  throw InputError(relative, "",
                   "not found; looked in " + looked +
                       " (run from a checkout, or name a suite: povbench "
                       "run SUITE.json)");
}

std::string InputPath(const std::string& given) {
  std::error_code error;
  if (std::filesystem::path(given).is_absolute() ||
      std::filesystem::exists(given, error)) {
    return given;  // Reading it says what is wrong, if anything.
  }
  std::string looked;
  if (std::optional<std::string> found = FirstFile(Places(given), &looked)) {
    return *found;
  }
  throw InputError(given, "",
                   "cannot open file: no such file; looked in " + looked);
}

}  // namespace povbench
