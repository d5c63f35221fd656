#include "report/page_figures.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "common/fixed_text.h"
#include "common/palette.h"
#include "common/random.h"
#include "report/pair_estimates.h"
#include "report/table_writer.h"

namespace povbench {

namespace {

using Interval = std::pair<double, double>;

struct Bar {
  size_t group = 0;
  size_t planner = 0;
  double value = 0.0;
  Interval ci{0.0, 0.0};
  std::string tip;  // The bar's tooltip: names, value and interval.
};

// Bars on a 0..1 axis, grouped by scenario.
struct Chart {
  std::string title;
  std::vector<std::string> groups;
  std::vector<Bar> bars;
  size_t planners = 0;
};

constexpr double kFontPx = 11.0;
constexpr double kTitlePx = 14.0;
constexpr double kBarPx = 14.0;
constexpr double kGapPx = 18.0;
constexpr double kPlotHeightPx = 160.0;
constexpr double kTopPx = 30.0;
// Scenario labels wider than their group are drawn slanted by this much.
constexpr double kSlant = 40.0 * std::numbers::pi / 180.0;

// A generous width of `text` at `px` (0.62 em a character, wider than a
// sans-serif font's average), so that an estimate rarely falls short.
double TextWidth(const std::string& text, double px) {
  size_t characters = 0;
  for (const unsigned char c : text) {
    characters += (c & 0xC0) != 0x80;  // Not a UTF-8 continuation byte.
  }
  return characters * 0.62 * px;
}

// Where everything of a chart goes, from its labels.
struct Layout {
  double left = 44.0;  // The axis' labels left of it.
  double group = 0.0;  // Width of a scenario's bars and gap.
  bool slanted = false;
  double bottom = 0.0;  // Below the plot: the scenario labels.
  double width = 0.0;
  double height = 0.0;
  double Y(double v) const { return kTopPx + kPlotHeightPx * (1.0 - v); }
};

Layout LayOut(const Chart& chart) {
  Layout l;
  l.group = kBarPx * std::max<size_t>(chart.planners, 1) + kGapPx;
  double label = 0.0;
  for (const std::string& g : chart.groups) {
    label = std::max(label, TextWidth(g, kFontPx));
  }
  l.slanted = label > l.group - 4.0;
  if (l.slanted) {
    // The first label reaches left of its group's centre.
    l.left = std::max(l.left, label * std::cos(kSlant) - l.group / 2 + 6.0);
    l.bottom = 14.0 + label * std::sin(kSlant) + kFontPx + 6.0;
  } else {
    l.bottom = 14.0 + kFontPx;
  }
  const double plot = l.group * chart.groups.size();
  l.width = std::max({l.left + plot + 12.0,
                      l.left + TextWidth(chart.title, kTitlePx) + 12.0, 160.0});
  l.height = kTopPx + kPlotHeightPx + l.bottom;
  return l;
}

void Axis(const Layout& l, std::ostringstream& svg) {
  for (int tick = 0; tick <= 4; ++tick) {
    const double y = l.Y(tick / 4.0);
    svg << "<line x1=\"" << l.left << "\" x2=\"" << l.width - 8 << "\" y1=\""
        << y << "\" y2=\"" << y << "\" stroke=\"#ddd\"/><text x=\""
        << l.left - 4 << "\" y=\"" << y + 4
        << "\" text-anchor=\"end\" font-size=\"10\">" << Fixed(tick / 4.0, 2)
        << "</text>";
  }
}

// A bar and its interval's whisker (with caps), its tooltip on both.
void DrawBar(const Layout& l, const Bar& b, std::ostringstream& svg) {
  const double x = l.left + b.group * l.group + kGapPx / 2 + b.planner * kBarPx;
  const double v = std::clamp(b.value, 0.0, 1.0);
  const double cx = x + (kBarPx - 2) / 2;
  const double lo = l.Y(std::clamp(b.ci.first, 0.0, 1.0));
  const double hi = l.Y(std::clamp(b.ci.second, 0.0, 1.0));
  svg << "<g class=\"bar\"><title>" << HtmlEscape(b.tip) << "</title><rect x=\""
      << x << "\" y=\"" << l.Y(v) << "\" width=\"" << kBarPx - 2
      << "\" height=\"" << kPlotHeightPx * v << "\" fill=\""
      << HexColour(TrackRgb(b.planner)) << "\"/><path class=\"ci\" d=\"M" << cx
      << " " << lo << "V" << hi << "M" << cx - 3 << " " << lo << "h6M" << cx - 3
      << " " << hi << "h6\" stroke=\"#222\" stroke-width=\"1.2\" "
      << "fill=\"none\"/></g>";
}

void GroupLabels(const Chart& chart, const Layout& l, std::ostringstream& svg) {
  for (size_t g = 0; g < chart.groups.size(); ++g) {
    const double x = l.left + g * l.group + l.group / 2;
    const double y = kTopPx + kPlotHeightPx + 14;
    svg << "<text x=\"" << x << "\" y=\"" << y << "\" font-size=\"" << kFontPx
        << "\"";
    if (l.slanted) {
      svg << " text-anchor=\"end\" transform=\"rotate(-40 " << x << " " << y
          << ")\"";
    } else {
      svg << " text-anchor=\"middle\"";
    }
    svg << ">" << HtmlEscape(chart.groups[g]) << "</text>";
  }
}

// The chart as a figure; `fit` marks it for the script's check that its
// text is inside (report/assets/plots.js).
std::string ChartSvg(const Chart& chart) {
  const Layout l = LayOut(chart);
  std::ostringstream svg;
  svg << "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" class=\"fit\" "
      << "width=\"" << l.width << "\" height=\"" << l.height
      << "\" viewBox=\"0 0 " << l.width << " " << l.height
      << "\" role=\"img\"><text x=\"" << l.left
      << "\" y=\"18\" font-weight=\"bold\" font-size=\"" << kTitlePx << "\">"
      << HtmlEscape(chart.title) << "</text>";
  Axis(l, svg);
  for (const Bar& b : chart.bars) {
    DrawBar(l, b, svg);
  }
  GroupLabels(chart, l, svg);
  svg << "</svg></figure>\n";
  return svg.str();
}

// The chart's groups and planners in the summary's order; each row's bar
// from `bar` (value and interval).
template <typename BarOf>
Chart ChartOf(const Report& report, const std::string& title, BarOf bar) {
  Chart chart;
  chart.title = title;
  chart.groups = SummaryOrder(report, &SummaryRow::scenario);
  const std::vector<std::string> planners =
      SummaryOrder(report, &SummaryRow::planner);
  chart.planners = planners.size();
  const auto index = [](const std::vector<std::string>& v,
                        const std::string& s) {
    return static_cast<size_t>(std::find(v.begin(), v.end(), s) - v.begin());
  };
  for (const SummaryRow& s : report.summary) {
    Bar b = bar(s);
    b.group = index(chart.groups, s.scenario);
    b.planner = index(planners, s.planner);
    // Shown beside its estimate, an interval must hold it.
    b.ci = {std::min(b.ci.first, b.value), std::max(b.ci.second, b.value)};
    b.tip = s.scenario + ", " + s.planner + ": " + Fixed(b.value, 3) + " [" +
            Fixed(b.ci.first, 3) + ", " + Fixed(b.ci.second, 3) + "], n " +
            std::to_string(s.n);
    chart.bars.push_back(std::move(b));
  }
  return chart;
}

// SPL's interval of a row without one in the report: the pair bootstrap
// of the summary (report/summary.cc seeds it by the row's names) over the
// row's episodes ("all": every scenario's).
Interval SplBootstrap(const Report& report, const SummaryRow& row) {
  std::vector<const EpisodeResult*> episodes;
  for (const EpisodeResult& e : report.episodes) {
    if (e.planner == row.planner &&
        (row.scenario == "all" || e.scenario == row.scenario)) {
      episodes.push_back(&e);
    }
  }
  const PairEstimates est = EstimateByPair(
      episodes, {}, HashString(row.scenario + "\x1f" + row.planner));
  const auto it = est.metric_ci95.find("spl");
  const double v = row.Metric("spl");
  return it != est.metric_ci95.end() ? it->second : Interval{v, v};
}

}  // namespace

std::string SuccessBarChart(const Report& report) {
  return ChartSvg(ChartOf(report, "Success rate", [](const SummaryRow& s) {
    return Bar{.value = s.success_rate, .ci = s.success_ci95};
  }));
}

std::string SplBarChart(const Report& report) {
  return ChartSvg(ChartOf(report, "SPL", [&](const SummaryRow& s) {
    const auto it = s.metric_ci95.find("spl");
    return Bar{
        .value = s.Metric("spl"),
        .ci = it != s.metric_ci95.end() ? it->second : SplBootstrap(report, s)};
  }));
}

}  // namespace povbench
