#pragma once

#include <string>
#include <vector>

#include "report/report.h"

namespace povbench {

// One trial as the BARN challenge's run.py appends it to its results file
// and its report_test.py reads it back: "world succeeded collided timeout
// time metric".
struct BarnLine {
  int world = 0;  // N of the scenario barn_N.
  bool succeeded = false;
  bool collided = false;
  bool timeout = false;  // Neither success nor collision (povbench's stuck
                         // and planner errors count here: BARN has only
                         // the time limit).
  double time_s = 0.0;
  double metric = 0.0;  // barn_score: 0 unless succeeded.
};

// The trials of `planner` in a report of BARN scenarios, in the report's
// order. Throws InputError naming `file` when an episode's scenario is not
// named barn_N or carries no barn_score, or the planner ran no episode.
std::vector<BarnLine> BarnLines(const Report& report,
                                const std::string& planner,
                                const std::string& file);

// "%d %d %d %d %.4f %.4f", as run.py writes a line.
std::string FormatBarnLine(const BarnLine& line);

// report_test.py's summary: each quantity averaged over a world's trials,
// then over the worlds (the time over successful trials only, and over the
// worlds with one).
struct BarnSummary {
  int worlds = 0;
  double time_s = 0.0;
  double metric = 0.0;
  double success = 0.0;
  double collision = 0.0;
  double timeout = 0.0;
};
BarnSummary SummarizeBarn(const std::vector<BarnLine>& lines);
// "Avg Time: %.4f, Avg Metric: %.4f, Avg Success: %.4f, Avg Collision:
// %.4f, Avg Timeout: %.4f", report_test.py's line.
std::string FormatBarnSummary(const BarnSummary& summary);

}  // namespace povbench
