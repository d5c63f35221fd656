#include "app/progress.h"

#include <cstdio>

#include <unistd.h>

namespace povbench {

namespace {

double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t)
      .count();
}

}  // namespace

ProgressBar::ProgressBar(Mode mode)
    : mode_(mode),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

ProgressBar::Mode ProgressBar::ForStderr() {
  return isatty(2) ? Mode::kBar : Mode::kLines;
}

std::string ProgressBar::Line(const RunProgress& p) const {
  const double elapsed = SecondsSince(start_);
  const double rate = elapsed > 0.0 ? (p.done - p.resumed) / elapsed : 0.0;
  const double eta = rate > 0.0 ? (p.planned - p.done) / rate : 0.0;
  char text[160];
  std::snprintf(text, sizeof(text),
                "%d/%d episodes, %.1f/s, ETA %d:%02d, %d %s", p.done, p.planned,
                rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60,
                p.successes, p.successes == 1 ? "success" : "successes");
  return text;
}

void ProgressBar::Show(const RunProgress& p) {
  if (mode_ == Mode::kQuiet) {
    return;
  }
  if (p.finished) {
    Finish(p);
    return;
  }
  const double since = SecondsSince(last_print_);
  if (mode_ == Mode::kBar) {
    if (since < 0.1 && p.done < p.planned) {
      return;
    }
    const int width = 30;
    const int filled = p.planned > 0 ? width * p.done / p.planned : width;
    std::string bar(filled, '=');
    bar.resize(width, ' ');
    std::fprintf(stderr, "\r[%s] %s   ", bar.c_str(), Line(p).c_str());
  } else {
    if (since < 5.0 && p.done < p.planned) {
      return;
    }
    std::fprintf(stderr, "povbench: %s\n", Line(p).c_str());
  }
  std::fflush(stderr);
  last_print_ = std::chrono::steady_clock::now();
}

void ProgressBar::Finish(const RunProgress& p) const {
  if (mode_ == Mode::kBar) {
    std::fprintf(stderr, "\n");
  }
  std::fprintf(stderr, "povbench: %s %d/%d episodes (%d %s) in %.1f s\n",
               p.interrupted ? "interrupted after" : "finished", p.done,
               p.planned, p.successes,
               p.successes == 1 ? "success" : "successes",
               SecondsSince(start_));
}

}  // namespace povbench
