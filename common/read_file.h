#pragma once

#include <string>

namespace povbench {

// The whole of a file's bytes (read in binary mode, so also for .npy).
// Throws InputError naming the file, "cannot open file", when it cannot be
// opened.
std::string ReadFile(const std::string& path);

}  // namespace povbench
