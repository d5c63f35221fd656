// `povbench html` on reports made here, each a shape the page must take:
// no success, every success, a mix; one scenario and many (with long
// names); one trial a pair and several. Each page is loaded in headless
// Chromium at 1400 px (test/app/chromium.h): its scripts run without an
// error, nothing is wider than the window, no figure cuts its text, every
// bar's whisker holds the bar's top. Then the numbers the page shows
// against values worked out by hand: Wilson's interval, Holm's adjusted p
// values, a box plot's quartiles, the episode chosen.
#include <algorithm>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/fixed_text.h"
#include "report/report.h"
#include "test/app/chromium.h"
#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Ep {
  std::string scenario;
  int pair = 0;
  int repeat = 0;
  std::string planner;
  bool success = true;
  double time_s = 10.0;
  double path_m = 5.0;
  double clearance_m = 0.3;
};

nlohmann::json EpisodeJson(const Ep& e) {
  const double optimal = 5.0;
  return {{"scenario", e.scenario},
          {"pair", e.pair},
          {"repeat", e.repeat},
          {"planner", e.planner},
          {"outcome", e.success ? "success" : "collision"},
          {"reason", e.success ? "" : "hit an obstacle"},
          {"time_s", e.time_s},
          {"path_length_m", e.path_m},
          {"optimal_length_m", optimal},
          {"spl", e.success ? optimal / std::max(optimal, e.path_m) : 0.0},
          {"min_clearance_m", e.success ? e.clearance_m : 0.0},
          {"collisions", e.success ? 0 : 1},
          {"actions", 100}};
}

// A report of `episodes` written to `dir`/name.json; its path.
std::string WriteReport(const std::vector<Ep>& episodes, const std::string& dir,
                        const std::string& name) {
  nlohmann::json j = {{"schema", "povbench.report/1"},
                      {"context", nlohmann::json::object()},
                      {"episodes", nlohmann::json::array()}};
  for (const Ep& e : episodes) {
    j["episodes"].push_back(EpisodeJson(e));
  }
  const std::string path = dir + "/" + name + ".json";
  testing::WriteText(path, j.dump());
  return path;
}

// Every scenario x planner x pair x trial; `success` decides each.
template <typename Success>
std::vector<Ep> Grid(const std::vector<std::string>& scenarios,
                     const std::vector<std::string>& planners, int pairs,
                     int repeats, Success success) {
  std::vector<Ep> out;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    for (size_t i = 0; i < planners.size(); ++i) {
      for (int p = 0; p < pairs; ++p) {
        for (int k = 0; k < repeats; ++k) {
          const bool ok = success(s, i, p, k);
          out.push_back({scenarios[s], p, k, planners[i], ok,
                         ok ? 10.0 + p + i : 60.0, 5.0 + 0.1 * p + 0.3 * i,
                         0.2 + 0.01 * p});
        }
      }
    }
  }
  return out;
}

struct Page {
  std::string dom;
  std::string log;
};

// `povbench html` of `report` (with `options`), loaded with the layout
// check; the address may name an episode (`fragment`, "#...").
Page LoadPage(const std::string& report, const std::string& dir,
              const std::string& options = "",
              const std::string& fragment = "") {
  const std::string page = dir + "/page.html";
  const auto r =
      testing::RunPovbench("html " + report + " --out " + page + options);
  EXPECT_EQ(r.status, 0) << r.err;
  Page out;
  const std::string checked = testing::WithLayoutCheck(page, dir);
  out.dom = testing::DumpDom("file://" + checked + fragment, dir, &out.log);
  return out;
}

// Each bar of the figures: its top and its whisker's ends (SVG y, down).
struct DrawnBar {
  double top, lo, hi;
};
std::vector<DrawnBar> Bars(const std::string& dom) {
  const std::regex bar(
      "<g class=\"bar\"><title>[^<]*</title><rect [^>]*y=\"([-+0-9.e]+)\"[^>]*>"
      "(?:</rect>)?<path class=\"ci\" d=\"M[-+0-9.e]+ "
      "([-+0-9.e]+)V([-+0-9.e]+)");
  std::vector<DrawnBar> out;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), bar);
       it != std::sregex_iterator(); ++it) {
    out.push_back(
        {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
  }
  return out;
}

// What every page must be: scripts done without an error, as wide as the
// window at most, no figure cut, every interval around its bar's top.
void ExpectSoundPage(const Page& page, size_t bars) {
  EXPECT_THAT(page.dom, HasSubstr("data-ready=\"1\"")) << page.log;
  EXPECT_THAT(page.log, Not(HasSubstr("Uncaught")));
  EXPECT_THAT(page.log, Not(HasSubstr(":ERROR:CONSOLE")));
  testing::ExpectFitsTheWindow(page.dom);
  const std::vector<DrawnBar> drawn = Bars(page.dom);
  EXPECT_EQ(drawn.size(), bars);
  for (const DrawnBar& b : drawn) {
    EXPECT_LE(b.hi, b.top + 1e-6);  // y grows downwards: hi above.
    EXPECT_GE(b.lo, b.top - 1e-6);
  }
}

const std::vector<std::string> kThree = {"povnav", "i-dwa", "dwa-full"};

TEST(HtmlPage, NoSuccessOneScenario) {
  const std::string dir = testing::TempDir("page-none");
  const auto report = WriteReport(
      Grid({"env1"}, kThree, 5, 1, [](auto...) { return false; }), dir, "r");
  const Page page = LoadPage(report, dir);
  ExpectSoundPage(page, 2 * 3);  // Success and SPL, a bar a planner.
  // Time and path are of successes: none, said once for each.
  EXPECT_THAT(page.dom, HasSubstr("None: no successes in this report."));
  // Wilson's interval of 0 of 5: [0, z^2 / (n + z^2)] = [0, 3.8415 / 8.8415].
  EXPECT_THAT(page.dom, HasSubstr("env1, povnav: 0.000 [0.000, 0.434], n 5"));
}

TEST(HtmlPage, EverySuccessManyScenariosWithLongNames) {
  const std::string dir = testing::TempDir("page-all");
  std::vector<std::string> scenarios;
  for (int s = 0; s < 14; ++s) {
    scenarios.push_back("a-rather-long-scenario-name-" + std::to_string(s));
  }
  const std::vector<std::string> planners = {"povnav", "i-dwa",    "povnav+",
                                             "i-dwa+", "dwa-full", "nav-stack"};
  const auto report = WriteReport(
      Grid(scenarios, planners, 4, 1, [](auto...) { return true; }), dir, "r");
  const Page page = LoadPage(report, dir);
  // 14 scenarios and "all", six planners, two charts.
  ExpectSoundPage(page, 2 * 15 * 6);
  // Wilson's interval of 56 of 56: [n / (n + z^2), 1] = [56 / 59.8415, 1].
  EXPECT_THAT(page.dom,
              HasSubstr("all, nav-stack: 1.000 [0.936, 1.000], n 56"));
}

// With repeats each bar's interval is the report's pair bootstrap (its
// summary's success_ci95 and ci95.spl), as the tooltips say.
TEST(HtmlPage, MixedSuccessWithRepeats) {
  const std::string dir = testing::TempDir("page-repeats");
  const auto report =
      WriteReport(Grid({"env1", "env2"}, kThree, 6, 3,
                       [](size_t s, size_t i, int p, int k) {
                         return (2 * p + 3 * k + 7 * i + 11 * s) % 5 > 1;
                       }),
                  dir, "r");
  const Page page = LoadPage(report, dir);
  ExpectSoundPage(page, 2 * 3 * 3);
  // With repeats the tests of record are the pair-level ones, adjusted.
  EXPECT_THAT(page.dom, HasSubstr("Permutation p (Holm)"));
  EXPECT_THAT(page.dom, HasSubstr(">Trials</th>"));
  const auto tip = [](const SummaryRow& s, double v,
                      std::pair<double, double> ci) {
    return s.scenario + ", " + s.planner + ": " + Fixed(v, 3) + " [" +
           Fixed(ci.first, 3) + ", " + Fixed(ci.second, 3) + "], n " +
           std::to_string(s.n);
  };
  int wide = 0;
  for (const SummaryRow& s : ReadReport(report).summary) {
    ASSERT_EQ(s.repeats, 3);
    EXPECT_THAT(page.dom, HasSubstr(tip(s, s.success_rate, s.success_ci95)));
    EXPECT_THAT(page.dom,
                HasSubstr(tip(s, s.Metric("spl"), s.metric_ci95.at("spl"))));
    wide += s.success_ci95.second - s.success_ci95.first > 0.1;
  }
  EXPECT_GT(wide, 0);  // Not every pair alike: intervals with a width.
}

TEST(HtmlPage, MixedSuccessOneScenarioOnePlanner) {
  const std::string dir = testing::TempDir("page-one");
  const auto report =
      WriteReport(Grid({"env1"}, {"povnav"}, 4, 1,
                       [](size_t, size_t, int p, int) { return p != 2; }),
                  dir, "r");
  const Page page = LoadPage(report, dir);
  ExpectSoundPage(page, 2);
  // No pair of planners: no paired tests, and the page does not say any.
  EXPECT_THAT(page.dom, Not(HasSubstr("Paired tests")));
  // Wilson's interval of 3 of 4 (worked by hand from z = 1.96:
  // (p + z^2/2n -/+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)).
  EXPECT_THAT(page.dom, HasSubstr("env1, povnav: 0.750 [0.301, 0.954], n 4"));
}

// McNemar's exact p by hand: a pair only one planner completed is one of
// b (or c); p = 2 P(X <= min(b, c)), X ~ Binomial(b + c, 1/2). a completes
// every pair, b fails pairs 0-5, c pairs 0-3: a vs b 6 / 0, p = 2 / 2^6 =
// 0.03125; a vs c 4 / 0, p = 2 / 2^4 = 0.125; b vs c 0 / 2, p = 2 / 2^2 =
// 0.5. Holm over the three: 3 x 0.03125 = 0.094, 2 x 0.125 = 0.250,
// 1 x 0.5 = 0.500.
std::vector<Ep> HolmExample() {
  return Grid({"s1"}, {"a", "b", "c"}, 10, 1, [](size_t, size_t i, int p, int) {
    return i == 0 || (i == 1 && p > 5) || (i == 2 && p > 3);
  });
}

// The row of the paired tests comparing `pair` ("a vs b"), as text.
std::string TestRow(const std::string& dom, const std::string& pair) {
  const size_t at = dom.find("<td>" + pair + "</td>");
  return at == std::string::npos ? ""
                                 : dom.substr(at, dom.find("</tr>", at) - at);
}

TEST(HtmlPage, HolmAdjustedPValuesAreTheHandWorkedOnes) {
  const std::string dir = testing::TempDir("page-holm");
  const auto report = WriteReport(HolmExample(), dir, "r");
  const Page holm = LoadPage(report, dir);  // Holm is the default.
  ExpectSoundPage(holm, 2 * 3);
  EXPECT_THAT(holm.dom, HasSubstr("McNemar p (Holm)"));
  EXPECT_THAT(holm.dom, HasSubstr("are Holm-adjusted"));
  EXPECT_THAT(TestRow(holm.dom, "a vs b"), HasSubstr(">0.094<"));
  EXPECT_THAT(TestRow(holm.dom, "a vs c"), HasSubstr(">0.250<"));
  EXPECT_THAT(TestRow(holm.dom, "b vs c"), HasSubstr(">0.500<"));

  const Page raw = LoadPage(report, dir, " --adjust none");
  EXPECT_THAT(raw.dom, HasSubstr("are not adjusted"));
  EXPECT_THAT(raw.dom, Not(HasSubstr("(Holm)")));
  EXPECT_THAT(TestRow(raw.dom, "a vs b"), HasSubstr(">0.031<"));
  EXPECT_THAT(TestRow(raw.dom, "a vs c"), HasSubstr(">0.125<"));
  EXPECT_THAT(TestRow(raw.dom, "b vs c"), HasSubstr(">0.500<"));
}

TEST(HtmlPage, AnUnknownAdjustmentIsOneLineAndExit2) {
  const std::string dir = testing::TempDir("page-bad");
  const auto report = WriteReport(HolmExample(), dir, "r");
  const auto r = testing::RunPovbench("html " + report + " --out " + dir +
                                      "/p.html --adjust bonferroni");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--adjust"));
  EXPECT_THAT(r.err, HasSubstr("\"bonferroni\" (known: holm, none)"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Times of a's successes 1, 2, 3, 4, 5 and 100 (sorted, n = 6): quartiles
// at (n - 1) q = 1.25, 2.5, 3.75 between neighbours: 2.25, 3.50, 4.75; the
// box length 2.5 reaches 3.75 beyond it, to 8.5: whiskers 1 and 5, 100
// beyond. Path length 7 every time: the box is one line.
TEST(HtmlPage, ABoxPlotShowsTheHandWorkedQuartiles) {
  const std::string dir = testing::TempDir("page-box");
  std::vector<Ep> episodes;
  const double times[] = {3, 1, 100, 5, 2, 4};
  for (int p = 0; p < 6; ++p) {
    episodes.push_back({"s1", p, 0, "a", true, times[p], 7.0, 0.5});
  }
  episodes.push_back({"s1", 6, 0, "a", false, 60.0, 1.0, 0.0});
  const Page page = LoadPage(WriteReport(episodes, dir, "r"), dir);
  ExpectSoundPage(page, 2);
  EXPECT_THAT(page.dom,
              HasSubstr("s1, a: n 6, median 3.50, quartiles 2.25\u20134.75, "
                        "whiskers 1.00\u20135.00, 1 beyond"));
  EXPECT_THAT(page.dom,
              HasSubstr("s1, a: n 6, median 7.00, quartiles 7.00\u20137.00, "
                        "whiskers 7.00\u20137.00<"));
  // Clearance of every episode: the collision's 0 is the seventh.
  EXPECT_THAT(page.dom, HasSubstr("s1, a: n 7, median 0.50"));
}

// The chosen episode's row is the one highlighted: the first failure when
// the address names none, else the one it names.
TEST(HtmlPage, TheChosenEpisodesRowIsHighlighted) {
  const std::string dir = testing::TempDir("page-chosen");
  const auto report = WriteReport(HolmExample(), dir, "r");
  const std::regex chosen(
      "<tr class=\"(ok|fail) chosen\" aria-selected=\"true\">"
      "<td>([^<]*)</td><td>([^<]*)</td><td>([^<]*)</td>"
      "<td>([^<]*)</td>");
  const Page first = LoadPage(report, dir);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(first.dom, m, chosen)) << first.log;
  // Failures first: b's and c's on pair 0 (b before c).
  EXPECT_EQ(m[1], "fail");
  EXPECT_EQ(m[2], "s1");
  EXPECT_EQ(m[3], "0");
  EXPECT_EQ(m[5], "b");
  EXPECT_EQ(std::distance(std::sregex_iterator(first.dom.begin(),
                                               first.dom.end(), chosen),
                          std::sregex_iterator()),
            1);

  const Page named = LoadPage(report, dir, "", "#s1/7/0/c");
  ASSERT_TRUE(std::regex_search(named.dom, m, chosen)) << named.log;
  EXPECT_EQ(m[1], "ok");
  EXPECT_EQ(m[3], "7");
  EXPECT_EQ(m[5], "c");
  EXPECT_THAT(named.dom, HasSubstr("<h3>s1, pair 7</h3>"));
}

}  // namespace
}  // namespace povbench
