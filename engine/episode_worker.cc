#include "engine/episode_worker.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <linux/close_range.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace povbench {
namespace {

using Clock = std::chrono::steady_clock;

// The wire: one kBeat byte after every planner call, then kResult and the
// episode's JSON until the end of the stream.
constexpr char kBeat = 'h';
constexpr char kResult = 'R';

// A worker that outlives its deadline this long is killed.
constexpr double kGraceS = 1.0;

bool WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

// The worker's side: never returns. _exit, not exit: the parent's atexit
// handlers and buffered streams are the parent's.
[[noreturn]] void BeWorker(int fd, const EpisodeResult& unstarted,
                           const WallLimits& limits,
                           const WorkerEpisode& episode) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // Dies with povbench (kill -9).
  // Other threads' workers' pipes, forked with us: holding their write ends
  // would keep their parents from seeing them end.
  ::close_range(3, static_cast<unsigned>(fd) - 1, 0);
  ::close_range(static_cast<unsigned>(fd) + 1, ~0u, 0);
  if (limits.worker_memory_mb > 0.0) {
    const rlim_t bytes = static_cast<rlim_t>(limits.worker_memory_mb * 1048576);
    const rlimit limit{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  const std::function<void()> beat = [fd] { WriteAll(fd, &kBeat, 1); };
  EpisodeResult result;
  try {
    result = episode(beat);
  } catch (const std::exception& e) {
    result = unstarted;
    result.outcome = Outcome::kPlannerError;
    result.reason = std::string("the worker failed: ") + e.what();
  } catch (...) {
    result = unstarted;
    result.outcome = Outcome::kPlannerError;
    result.reason = "the worker failed with a non-standard exception";
  }
  const std::string text = kResult + ToJson(result).dump();
  ::_exit(WriteAll(fd, text.data(), text.size()) ? 0 : 1);
}

// What the parent saw of a worker.
struct WorkerWatch {
  int beats = 0;
  std::string payload;  // After kResult.
  bool result_begun = false;
  std::string timeout;  // Why it was killed for time, if it was.
  bool cancelled = false;
};

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Reads the worker's stream until its end, killing the worker when a
// deadline passes or the run is cancelled.
void Watch(int fd, pid_t pid, const WallLimits& limits,
           const std::atomic<bool>& cancel, WorkerWatch* watch) {
  const Clock::time_point began = Clock::now();
  Clock::time_point last_beat = began;
  char buffer[65536];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready > 0) {
      const ssize_t n = ::read(fd, buffer, sizeof(buffer));
      if (n == 0) {
        return;  // The worker ended (or closed its end).
      }
      if (n < 0) {
        if (errno == EINTR) {
          continue;
        }
        return;
      }
      for (ssize_t i = 0; i < n; ++i) {
        if (watch->result_begun) {
          watch->payload.append(buffer + i, static_cast<size_t>(n - i));
          break;
        }
        if (buffer[i] == kBeat) {
          ++watch->beats;
          last_beat = Clock::now();
        } else if (buffer[i] == kResult) {
          watch->result_begun = true;
        }
      }
    }
    if (watch->result_begun) {
      continue;  // Finishing: the result is on its way.
    }
    std::string why;
    if (cancel.load()) {
      watch->cancelled = true;
    } else if (SecondsSince(last_beat) > limits.call_s + kGraceS) {
      why = CallLimitReason(limits, 0.0) + " (the worker was killed)";
    } else if (SecondsSince(began) > limits.episode_s + kGraceS) {
      why = EpisodeLimitReason(limits) + " (the worker was killed)";
    }
    if (watch->cancelled || !why.empty()) {
      watch->timeout = why;
      ::kill(pid, SIGKILL);
      return;
    }
  }
}

// The episode as the worker ended it.
EpisodeResult Conclude(const EpisodeResult& unstarted, const WorkerWatch& watch,
                       int status) {
  EpisodeResult failed = unstarted;
  failed.actions = watch.beats;
  if (!watch.timeout.empty()) {
    failed.outcome = Outcome::kPlannerTimeout;
    failed.reason = watch.timeout;
    return failed;
  }
  failed.outcome = Outcome::kPlannerError;
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    failed.reason = "the planner's worker was killed by signal " +
                    std::to_string(signal) + " (" + ::strsignal(signal) +
                    ") after " + std::to_string(watch.beats) + " actions";
    return failed;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0 || !watch.result_begun) {
    failed.reason = "the planner's worker exited with status " +
                    std::to_string(code) + " after " +
                    std::to_string(watch.beats) +
                    " actions, before the episode ended (exit() in the "
                    "planner?)";
    return failed;
  }
  try {
    return EpisodeResultFromJson(nlohmann::json::parse(watch.payload));
  } catch (const std::exception& e) {
    failed.reason =
        std::string("the planner's worker returned a malformed result: ") +
        e.what();
    return failed;
  }
}

}  // namespace

EpisodeResult RunEpisodeInWorker(const EpisodeResult& unstarted,
                                 const WallLimits& limits,
                                 const WorkerEpisode& episode,
                                 const std::atomic<bool>& cancel) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot make a pipe for a worker: ") +
                             std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot fork a worker: ") +
                             std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    BeWorker(fds[1], unstarted, limits, episode);
  }
  ::close(fds[1]);
  WorkerWatch watch;
  Watch(fds[0], pid, limits, cancel, &watch);
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (watch.cancelled) {
    return unstarted;
  }
  return Conclude(unstarted, watch, status);
}

}  // namespace povbench
