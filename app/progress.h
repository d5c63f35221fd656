#pragma once

#include <chrono>
#include <string>

#include "engine/runner.h"

namespace povbench {

// A run's progress on stderr: a bar redrawn in place on a terminal
// (episodes done, rate, ETA, successes so far), plain lines every few
// seconds otherwise, and a closing line.
class ProgressBar {
 public:
  enum class Mode { kQuiet, kLines, kBar };
  explicit ProgressBar(Mode mode);
  // kBar when stderr is a terminal, else kLines.
  static Mode ForStderr();

  void Show(const RunProgress& progress);

 private:
  std::string Line(const RunProgress& p) const;
  void Finish(const RunProgress& p) const;

  Mode mode_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace povbench
