#pragma once

#include <chrono>

#include <time.h>

namespace povbench {

// Wall (steady clock) and thread CPU time around one planner call.
class ComputeTimer {
 public:
  void Start() {
    wall_start_ = std::chrono::steady_clock::now();
    cpu_start_ = ThreadCpuSeconds();
  }
  // Milliseconds since Start().
  double WallMs() const {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now() - wall_start_)
        .count();
  }
  double CpuMs() const { return 1000.0 * (ThreadCpuSeconds() - cpu_start_); }

 private:
  static double ThreadCpuSeconds() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }

  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_ = 0.0;
};

}  // namespace povbench
