#pragma once

#include <atomic>
#include <thread>

namespace povbench {

// While alive, SIGINT and SIGTERM do not kill the process: a watcher thread
// takes them (sigtimedwait) and sets `cancelled()`, so a run can stop
// cleanly and write what it finished. No global state: the flag lives here.
// Create it before any other thread, so that all inherit the blocked mask.
class InterruptWatch {
 public:
  InterruptWatch();
  ~InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  const std::atomic<bool>& cancelled() const { return cancelled_; }

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<bool> done_{false};
  std::thread watcher_;
};

}  // namespace povbench
