#pragma once

#include <cstddef>
#include <string>

namespace povbench {

// The largest scenario, suite, rules or other hand-written input read
// (every one in the repository is under 1 MiB): a bigger file is refused
// before it is read, rather than after seconds and gigabytes of parsing.
inline constexpr size_t kMaxInputFileBytes = size_t{64} << 20;  // 64 MiB
// The largest report read (a large sweep's report is tens of MiB).
inline constexpr size_t kMaxReportFileBytes = size_t{1} << 30;  // 1 GiB

// The whole of a file's bytes (read in binary mode, so also for .npy), at
// most `max_bytes`. Throws InputError naming the file and the problem
// (cannot open it and why: missing, a directory, a symlink loop, too big).
std::string ReadFile(const std::string& path,
                     size_t max_bytes = kMaxInputFileBytes);
// The same for a path that must name a regular file: a missing path or a
// directory is "no such file", which tells the user more.
std::string ReadRegularFile(const std::string& path,
                            size_t max_bytes = kMaxInputFileBytes);

}  // namespace povbench
