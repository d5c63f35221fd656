#include "app/data_paths.h"

#include <filesystem>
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

}  // namespace

std::string DefaultDataPath(const std::string& relative) {
  std::vector<std::filesystem::path> places = {relative};
  const std::filesystem::path bin = BinaryFolder();
  if (!bin.empty()) {
    places.push_back(bin.parent_path() / relative);
    places.push_back(bin.parent_path() / "share" / "povbench" / relative);
  }
  std::string looked;
  for (const std::filesystem::path& p : places) {
    std::error_code error;
    if (std::filesystem::is_regular_file(p, error)) {
      return p.lexically_normal().string();
    }
    looked += (looked.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  throw InputError(relative, "",
                   "not found; looked in " + looked +
                       " (run from a checkout, or name a suite: povbench "
                       "run SUITE.json)");
}

}  // namespace povbench
