// The CI gate on hand-made reports.
#include "report/gate.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/report.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

// Two scenarios, one planner, ten pairs each, 8 successes in each, every
// action about `ms` milliseconds of wall time and `cpu_ms` of CPU time.
Report Baseline(double ms = 1.0, double cpu_ms = 1.0) {
  Report r;
  for (const char* s : {"e1", "e2"}) {
    for (int pair = 0; pair < 10; ++pair) {
      EpisodeResult e;
      e.scenario = s;
      e.pair = pair;
      e.planner = "p";
      e.outcome = pair < 8 ? Outcome::kSuccess : Outcome::kTimeout;
      e.path_length_m = 10.0;
      e.optimal_length_m = 9.0;
      e.spl = e.success() ? 0.9 : 0.0;
      e.compute_ms = {ms, ms, ms, ms, 50};
      for (int k = 0; k < 50; ++k) {
        e.compute_hist.Add(ms);
        if (cpu_ms >= 0.0) {  // < 0: a report without CPU times
          e.compute_cpu_hist.Add(cpu_ms);
        }
      }
      r.episodes.push_back(e);
    }
  }
  Summarize(&r);
  return r;
}

TEST(Gate, AReportPassesAgainstItself) {
  const Report base = Baseline();
  const GateResult g = Gate(base, base, GateRules{}, "r.json");
  EXPECT_TRUE(g.passed);
  EXPECT_EQ(g.compared_rows, 3);  // e1, e2 and all.
  EXPECT_THAT(FormatGate(g), HasSubstr("gate passed: 0 of"));
}

// The report without the episodes `drop` returns true for, summarised.
template <typename Drop>
Report Without(const Report& base, Drop drop) {
  Report r;
  for (const EpisodeResult& e : base.episodes) {
    if (!drop(e)) {
      r.episodes.push_back(e);
    }
  }
  Summarize(&r);
  return r;
}

// The failed checks of a gate as "scenario/planner/rule".
std::vector<std::string> Failures(const GateResult& g) {
  std::vector<std::string> out;
  for (const GateCheck& c : g.checks) {
    if (!c.passed) {
      out.push_back(c.scenario + "/" + c.planner + "/" + c.rule);
    }
  }
  return out;
}

TEST(Gate, FailsAReportThatLacksARowOfTheBaseline) {
  // Only e1's episodes: e2's row is missing, and so is "all" (a report of
  // one scenario pools none). Every metric of e1 is as the baseline's.
  const Report base = Baseline();
  const Report half =
      Without(base, [](const EpisodeResult& e) { return e.scenario == "e2"; });
  const GateResult g = Gate(base, half, GateRules{}, "r.json");
  EXPECT_FALSE(g.passed);
  EXPECT_THAT(Failures(g),
              ::testing::UnorderedElementsAre("e2/p/pairs x trials covered",
                                              "all/p/pairs x trials covered"));
  const std::string table = FormatGate(g);
  EXPECT_THAT(table, HasSubstr("| **FAIL** | e2 | p | pairs x trials covered "
                               "| 10 pairs x 1 | row missing |"));
  EXPECT_THAT(table, HasSubstr("| all | p | pairs x trials covered | 20 pairs "
                               "x 1 | row missing |"));
}

TEST(Gate, FailsAReportWithFewerPairsOrTrialsThanTheBaseline) {
  const Report base = Baseline();
  // Pairs 0..6 of each scenario: 7 of 10, with 7 successes of 7 (better).
  const Report fewer =
      Without(base, [](const EpisodeResult& e) { return e.pair >= 7; });
  EXPECT_EQ(Failures(Gate(base, fewer, GateRules{}, "r.json")).size(), 3u);
  // Three trials a pair in the baseline, two now.
  Report three;
  Report two;
  for (const EpisodeResult& e : base.episodes) {
    for (int k = 0; k < 3; ++k) {
      EpisodeResult t = e;
      t.repeat = k;
      three.episodes.push_back(t);
      if (k < 2) {
        two.episodes.push_back(t);
      }
    }
  }
  Summarize(&three);
  Summarize(&two);
  ASSERT_EQ(three.summary[0].repeats, 3);
  const GateResult g = Gate(three, two, GateRules{}, "r.json");
  EXPECT_FALSE(g.passed);
  EXPECT_THAT(FormatGate(g), HasSubstr("| 10 pairs x 3 | 10 pairs x 2 |"));
  EXPECT_TRUE(Gate(two, three, GateRules{}, "r.json").passed);
}

TEST(Gate, FailsASuccessDropOfTwentyPoints) {
  const Report base = Baseline();
  Report worse = base;
  for (EpisodeResult& e : worse.episodes) {
    if (e.scenario == "e2" && (e.pair == 0 || e.pair == 1)) {
      e.outcome = Outcome::kCollision;  // 8/10 -> 6/10 in e2.
      e.spl = 0.0;
    }
  }
  Summarize(&worse);
  const GateResult g = Gate(base, worse, GateRules{}, "r.json");
  EXPECT_FALSE(g.passed);
  const std::string text = FormatGate(g);
  EXPECT_THAT(
      text,
      HasSubstr(
          "| **FAIL** | e2 | p | success rate | 0.800 | 0.600 | >= 0.700 |"));
  EXPECT_THAT(text,
              HasSubstr("| **FAIL** | e2 | p | collisions | 0 | 2 | <= 0 |"));
  EXPECT_THAT(text, HasSubstr("| pass | e1 | p | success rate |"));
  EXPECT_THAT(text, HasSubstr("gate FAILED"));
}

TEST(Gate, FailsDoubledComputeP95AndSaysWhy) {
  const Report base = Baseline(1.0, 1.0);
  const Report slow = Baseline(2.0, 2.0);
  const GateResult g = Gate(base, slow, GateRules{}, "r.json");
  EXPECT_FALSE(g.passed);
  int failed = 0;
  for (const GateCheck& c : g.checks) {
    if (!c.passed) {
      ++failed;
      EXPECT_EQ(c.rule, "compute p95 ms (cpu)");
    }
  }
  EXPECT_EQ(failed, 3);
  // Within the ratio it passes: 1.3 x is under the default 1.5 x.
  EXPECT_TRUE(Gate(base, Baseline(1.3, 1.3), GateRules{}, "r.json").passed);
}

TEST(Gate, ComputeIsGatedOnCpuTimeUnlessWallIsAskedFor) {
  // A busy runner: wall time tripled by preemption, CPU time unchanged.
  const Report base = Baseline(1.0, 1.0);
  const Report busy = Baseline(3.0, 1.0);
  EXPECT_TRUE(Gate(base, busy, GateRules{}, "r.json").passed);
  GateRules wall;
  wall.compute_clock = "wall";
  const GateResult g = Gate(base, busy, wall, "r.json");
  EXPECT_FALSE(g.passed);
  for (const GateCheck& c : g.checks) {
    if (!c.passed) {
      EXPECT_EQ(c.rule, "compute p95 ms");
    }
  }
  // A baseline without CPU times (an older report) falls back to wall time.
  const GateResult old = Gate(Baseline(1.0, -1.0), busy, GateRules{}, "r.json");
  EXPECT_FALSE(old.passed);
  for (const GateCheck& c : old.checks) {
    if (!c.passed) {
      EXPECT_EQ(c.rule, "compute p95 ms");
    }
  }
}

TEST(Gate, ComputeLimitsScaleWithTheMachinesSpeed) {
  // The baseline's machine ran the fixed workload in 1 ms, the candidate's
  // in 2 ms: planner calls twice as long are the same code, not a
  // regression; three times as long is 1.5 x slower code and fails.
  Report base = Baseline(1.0, 1.0);
  base.context["machine_speed_ms"] = 1.0;
  Report slower_machine = Baseline(2.0, 2.0);
  slower_machine.context["machine_speed_ms"] = 2.0;
  const GateResult g = Gate(base, slower_machine, GateRules{}, "r.json");
  EXPECT_TRUE(g.passed);
  EXPECT_DOUBLE_EQ(g.machine_scale, 2.0);
  EXPECT_THAT(FormatGate(g), HasSubstr("compute limits scaled by 2.000"));
  Report slower_code = Baseline(3.2, 3.2);
  slower_code.context["machine_speed_ms"] = 2.0;
  EXPECT_FALSE(Gate(base, slower_code, GateRules{}, "r.json").passed);
  // Switched off, or with a report that has no machine speed, the limits
  // are not scaled.
  GateRules unscaled;
  unscaled.compute_machine_scale = false;
  EXPECT_FALSE(Gate(base, slower_machine, unscaled, "r.json").passed);
  const GateResult old =
      Gate(Baseline(1.0, 1.0), slower_machine, GateRules{}, "r.json");
  EXPECT_FALSE(old.passed);
  EXPECT_DOUBLE_EQ(old.machine_scale, 1.0);
}

// `successes[p]` of `trials` trials on pair p, one scenario, planner "p".
Report WithRepeats(const std::vector<int>& successes, int trials) {
  Report r;
  for (size_t pair = 0; pair < successes.size(); ++pair) {
    for (int k = 0; k < trials; ++k) {
      EpisodeResult e;
      e.scenario = "e1";
      e.pair = static_cast<int>(pair);
      e.repeat = k;
      e.planner = "p";
      e.outcome = k < successes[pair] ? Outcome::kSuccess : Outcome::kTimeout;
      e.spl = e.success() ? 0.9 : 0.0;
      r.episodes.push_back(e);
    }
  }
  Summarize(&r);
  return r;
}

TEST(Gate, WithRepeatsADropMustBeSignificantOnThePairs) {
  // Four pairs of 5 trials; two sensitive pairs lose 2 and 3 trials under
  // another seed: 0.75 -> 0.50 is beyond the 0.10 limit, but two pairs
  // cannot make a significant sign-flip test (one-sided: 1 of 4 patterns
  // is as low, p = 0.25), so it passes.
  const Report base = WithRepeats({5, 5, 3, 2}, 5);
  const Report noisy = WithRepeats({5, 5, 1, 0}, 5);
  const GateResult g = Gate(base, noisy, GateRules{}, "r.json");
  EXPECT_TRUE(g.passed) << FormatGate(g);
  EXPECT_THAT(FormatGate(g), HasSubstr("success rate (pairs)"));
  EXPECT_THAT(FormatGate(g), HasSubstr("pairs p = 0.250"));
  // Ten pairs each losing 2 of 5 trials: 0.80 -> 0.40, and all ten pairs
  // worse: exact one-sided p = 1 / 2^10 = 0.001, so it fails.
  const Report wide = WithRepeats(std::vector<int>(10, 4), 5);
  const Report regressed = WithRepeats(std::vector<int>(10, 2), 5);
  const GateResult r = Gate(wide, regressed, GateRules{}, "r.json");
  EXPECT_FALSE(r.passed);
  EXPECT_THAT(FormatGate(r), HasSubstr("pairs p = 0.001"));
}

TEST(Gate, PairedDropByMcNemarAndRulesOff) {
  // Ten pairs lost in one scenario of 20 pairs: significant, p = 0.002.
  Report base;
  for (int pair = 0; pair < 20; ++pair) {
    EpisodeResult e;
    e.scenario = "e1";
    e.pair = pair;
    e.planner = "p";
    e.outcome = Outcome::kSuccess;
    e.spl = 0.9;
    base.episodes.push_back(e);
  }
  Summarize(&base);
  Report worse = base;
  for (int pair = 0; pair < 10; ++pair) {
    worse.episodes[pair].outcome = Outcome::kStuck;
  }
  Summarize(&worse);
  GateRules rules;
  rules.success_drop = 0.6;  // Lenient on the rate alone...
  rules.spl_drop = -1.0;     // ... SPL off ...
  const GateResult g = Gate(base, worse, rules, "r.json");
  EXPECT_FALSE(g.passed);  // ... but McNemar still catches it.
  bool mcnemar_failed = false;
  for (const GateCheck& c : g.checks) {
    mcnemar_failed =
        mcnemar_failed || (!c.passed && c.rule == "paired drop (McNemar)");
    EXPECT_NE(c.rule, "SPL");
  }
  EXPECT_TRUE(mcnemar_failed);
}

TEST(Gate, ReportsOfAnotherSuiteAreAnError) {
  Report other = Baseline();
  for (EpisodeResult& e : other.episodes) {
    e.scenario = "elsewhere";
  }
  Summarize(&other);
  EXPECT_THROW(Gate(Baseline(), other, GateRules{}, "r.json"), std::exception);
}

}  // namespace
}  // namespace povbench
