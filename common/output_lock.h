#pragma once

#include <string>

namespace povbench {

// An exclusive claim on an output file (a report) for the life of the
// object, so that two runs writing the same `--out` at once cannot both
// say "report written" while one loses the other's results. The claim is
// an flock on `PATH.lock`, which names its holder (process id, host, time,
// command); the lock file is removed when the claim ends, and a crash
// leaves no claim behind (the kernel drops the flock with the process).
class OutputLock {
 public:
  // Throws InputError naming the file and the holder when another process
  // holds the claim, or the folder cannot be written.
  OutputLock(const std::string& path, const std::string& holder);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static std::string LockPath(const std::string& path);

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace povbench
