#include "app/output_path.h"

#include <filesystem>

#include "common/input_error.h"

namespace povbench {

void CheckOutputPath(const std::string& out,
                     const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(out, error)) {
    throw InputError("--out", "", out + " is a directory; give a file name");
  }
  if (!fs::exists(out, error)) {
    return;  // A new file overwrites nothing.
  }
  for (const std::string& input : inputs) {
    if (fs::equivalent(out, input, error) && !error) {
      throw InputError("--out", "",
                       out + " is also an input (" + input +
                           "); writing it would overwrite that input");
    }
  }
}

}  // namespace povbench
