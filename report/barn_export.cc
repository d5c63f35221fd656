#include "report/barn_export.h"

#include <cstdio>
#include <map>

#include "common/input_error.h"

namespace povbench {

namespace {

// N of "barn_N", or -1.
int BarnWorld(const std::string& scenario) {
  const std::string prefix = "barn_";
  if (scenario.rfind(prefix, 0) != 0 || scenario.size() == prefix.size()) {
    return -1;
  }
  int n = 0;
  for (size_t i = prefix.size(); i < scenario.size(); ++i) {
    if (scenario[i] < '0' || scenario[i] > '9' || n > 100000) {
      return -1;
    }
    n = 10 * n + (scenario[i] - '0');
  }
  return n;
}

}  // namespace

std::vector<BarnLine> BarnLines(const Report& report,
                                const std::string& planner,
                                const std::string& file) {
  std::vector<BarnLine> out;
  for (size_t i = 0; i < report.episodes.size(); ++i) {
    const EpisodeResult& e = report.episodes[i];
    if (e.planner != planner) {
      continue;
    }
    const std::string place = "episodes[" + std::to_string(i) + "]";
    BarnLine line;
    line.world = BarnWorld(e.scenario);
    if (line.world < 0) {
      throw InputError(file, place,
                       "scenario \"" + e.scenario +
                           "\" is not a BARN world "
                           "(barn_N, as import-barn names them)");
    }
    if (!e.barn_score) {
      throw InputError(file, place,
                       "no barn_score: the scenario has no `barn` reference "
                       "length");
    }
    line.succeeded = e.outcome == Outcome::kSuccess;
    line.collided = e.outcome == Outcome::kCollision;
    line.timeout = !line.succeeded && !line.collided;
    line.time_s = e.time_s;
    line.metric = *e.barn_score;
    out.push_back(line);
  }
  if (out.empty()) {
    throw InputError(file, "episodes",
                     "no episode of planner \"" + planner + "\"");
  }
  return out;
}

std::string FormatBarnLine(const BarnLine& l) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%d %d %d %d %.4f %.4f", l.world,
                l.succeeded ? 1 : 0, l.collided ? 1 : 0, l.timeout ? 1 : 0,
                l.time_s, l.metric);
  return buffer;
}

BarnSummary SummarizeBarn(const std::vector<BarnLine>& lines) {
  struct World {
    int trials = 0, successes = 0, collisions = 0, timeouts = 0;
    double metric = 0.0, success_time = 0.0;
  };
  std::map<int, World> worlds;
  for (const BarnLine& l : lines) {
    World& w = worlds[l.world];
    ++w.trials;
    w.successes += l.succeeded;
    w.collisions += l.collided;
    w.timeouts += l.timeout;
    w.metric += l.metric;
    if (l.succeeded) {
      w.success_time += l.time_s;
    }
  }
  BarnSummary s;
  s.worlds = static_cast<int>(worlds.size());
  int timed = 0;
  for (const auto& [n, w] : worlds) {
    s.success += static_cast<double>(w.successes) / w.trials;
    s.collision += static_cast<double>(w.collisions) / w.trials;
    s.timeout += static_cast<double>(w.timeouts) / w.trials;
    s.metric += w.metric / w.trials;
    if (w.successes > 0) {
      s.time_s += w.success_time / w.successes;
      ++timed;
    }
  }
  if (s.worlds > 0) {
    s.success /= s.worlds;
    s.collision /= s.worlds;
    s.timeout /= s.worlds;
    s.metric /= s.worlds;
  }
  s.time_s = timed > 0 ? s.time_s / timed : 0.0;
  return s;
}

std::string FormatBarnSummary(const BarnSummary& s) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "Avg Time: %.4f, Avg Metric: %.4f, Avg Success: %.4f, Avg "
                "Collision: %.4f, Avg Timeout: %.4f",
                s.time_s, s.metric, s.success, s.collision, s.timeout);
  return buffer;
}

}  // namespace povbench
