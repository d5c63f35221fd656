#include "app/interrupt.h"

#include <ctime>

#include <pthread.h>
#include <signal.h>

namespace povbench {

InterruptWatch::InterruptWatch() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([this, set] {
    const timespec wait{0, 100'000'000};  // 100 ms
    while (!done_.load()) {
      if (sigtimedwait(&set, nullptr, &wait) > 0) {
        cancelled_.store(true);
      }
    }
  });
}

InterruptWatch::~InterruptWatch() {
  done_.store(true);
  watcher_.join();
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace povbench
