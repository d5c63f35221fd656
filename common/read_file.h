#pragma once

#include <string>

namespace povbench {

// The whole of a file's bytes (read in binary mode, so also for .npy).
// Throws InputError naming the file, "cannot open file", when it cannot be
// opened.
std::string ReadFile(const std::string& path);
// The same for a path that must name a regular file: a missing path or a
// directory is "no such file", which tells the user more.
std::string ReadRegularFile(const std::string& path);

}  // namespace povbench
