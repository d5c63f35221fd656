#include "common/output_lock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "common/input_error.h"
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace povbench {
namespace {

std::string HolderLine(const std::string& holder) {
  char host[256] = "";
  ::gethostname(host, sizeof(host) - 1);
  char when[32] = "";
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return "pid " + std::to_string(::getpid()) + " on " + host + " since " +
         when + ": " + holder;
}

// What the lock file says of its holder (its first line, bounded).
std::string ReadHolder(int fd) {
  char text[512] = "";
  const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
  std::string line(text, n > 0 ? static_cast<size_t>(n) : 0);
  line = line.substr(0, line.find('\n'));
  return line.empty() ? "an unknown process" : line;
}

// True when `fd` is still the file at `path` (not one unlinked by a
// holder that finished between our open and our flock).
bool StillAt(int fd, const std::string& path) {
  struct stat open_file {
  }, named{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 &&
         open_file.st_dev == named.st_dev && open_file.st_ino == named.st_ino;
}

}  // namespace

std::string OutputLock::LockPath(const std::string& path) {
  return path + ".lock";
}

OutputLock::OutputLock(const std::string& path, const std::string& holder)
    : lock_path_(LockPath(path)) {
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(target.parent_path(), error);
  }
  for (;;) {
    fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw InputError(path, "",
                       "cannot write here (lock file " + lock_path_ +
                           "): " + std::strerror(errno));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string who = ReadHolder(fd_);
      ::close(fd_);
      fd_ = -1;
      throw InputError(path, "",
                       "is being written by another run (" + who +
                           "); wait for it to end or choose another --out");
    }
    if (StillAt(fd_, lock_path_)) {
      break;
    }
    ::close(fd_);  // Its holder removed it as we opened it: try again.
  }
  const std::string line = HolderLine(holder) + "\n";
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, line.data(), line.size(), 0) < 0) {
    // The claim holds without the note; the holder is then "unknown".
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) {
    ::unlink(lock_path_.c_str());  // Still holding it: no one else can.
    ::close(fd_);
  }
}

}  // namespace povbench
