#include "report/table.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "common/fixed_text.h"
#include "common/input_error.h"
#include "report/metrics.h"
#include "report/outcome.h"

namespace povbench {

namespace {

std::string PValue(double p) {
  if (p < 0.001) {
    return "<0.001";
  }
  return Fixed(p, 3);
}

// A table as rows of cells, with a flag per cell for "best", rendered in
// one of the formats.
struct Cell {
  std::string text;
  bool best = false;
};
using Row = std::vector<Cell>;

std::string HtmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string EscapeLatex(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '%' || c == '&' || c == '#') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

void RenderMarkdown(const std::vector<std::string>& header,
                    const std::vector<Row>& rows,
                    const std::vector<bool>& numeric, std::ostream& out) {
  out << "|";
  for (const std::string& h : header)
    out << " " << h << " |";
  out << "\n|";
  for (size_t i = 0; i < header.size(); ++i)
    out << (numeric[i] ? " ---: |" : " --- |");
  out << "\n";
  for (const Row& row : rows) {
    out << "|";
    for (const Cell& c : row) {
      out << " " << (c.best ? "**" + c.text + "**" : c.text) << " |";
    }
    out << "\n";
  }
}

void RenderCsv(const std::vector<std::string>& header,
               const std::vector<Row>& rows, std::ostream& out) {
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos)
      return s;
    std::string q = "\"";
    for (char c : s) {
      q += c;
      if (c == '"')
        q += '"';
    }
    return q + "\"";
  };
  for (size_t i = 0; i < header.size(); ++i)
    out << (i ? "," : "") << quote(header[i]);
  out << ",best\n";
  for (const Row& row : rows) {
    std::string best;
    for (size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "") << quote(row[i].text);
      if (row[i].best)
        best += (best.empty() ? "" : ";") + header[i];
    }
    out << "," << quote(best) << "\n";
  }
}

void RenderLatex(const std::vector<std::string>& header,
                 const std::vector<Row>& rows, const std::vector<bool>& numeric,
                 const std::vector<size_t>& group_starts, std::ostream& out) {
  out << "\\begin{tabular}{";
  for (size_t i = 0; i < header.size(); ++i)
    out << (numeric[i] ? "r" : "l");
  out << "}\n\\toprule\n";
  for (size_t i = 0; i < header.size(); ++i) {
    out << (i ? " & " : "") << EscapeLatex(header[i]);
  }
  out << " \\\\\n\\midrule\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r > 0 && std::find(group_starts.begin(), group_starts.end(), r) !=
                     group_starts.end()) {
      out << "\\midrule\n";
    }
    for (size_t i = 0; i < rows[r].size(); ++i) {
      const std::string t = EscapeLatex(rows[r][i].text);
      out << (i ? " & " : "") << (rows[r][i].best ? "\\textbf{" + t + "}" : t);
    }
    out << " \\\\\n";
  }
  out << "\\bottomrule\n\\end{tabular}\n";
}

// A sortable HTML table (the page's script sorts a column on a click of
// its header by the number a cell starts with, or its text).
void RenderHtml(const std::vector<std::string>& header,
                const std::vector<Row>& rows, const std::vector<bool>& numeric,
                std::ostream& out) {
  out << "<table class=\"sortable\">\n<thead><tr>";
  for (size_t i = 0; i < header.size(); ++i) {
    out << "<th" << (numeric[i] ? " class=\"num\"" : "") << ">"
        << HtmlEscape(header[i]) << "</th>";
  }
  out << "</tr></thead>\n<tbody>\n";
  for (const Row& row : rows) {
    out << "<tr>";
    for (size_t i = 0; i < row.size(); ++i) {
      const std::string t = HtmlEscape(row[i].text);
      out << "<td" << (numeric[i] ? " class=\"num\"" : "") << ">"
          << (row[i].best ? "<b>" + t + "</b>" : t) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</tbody></table>\n";
}

std::string Render(const std::vector<std::string>& header,
                   const std::vector<Row>& rows, TableFormat format,
                   const std::vector<bool>& numeric,
                   const std::vector<size_t>& group_starts) {
  std::ostringstream out;
  switch (format) {
    case TableFormat::kMarkdown:
      RenderMarkdown(header, rows, numeric, out);
      break;
    case TableFormat::kCsv:
      RenderCsv(header, rows, out);
      break;
    case TableFormat::kLatex:
      RenderLatex(header, rows, numeric, group_starts, out);
      break;
    case TableFormat::kHtml:
      RenderHtml(header, rows, numeric, out);
      break;
  }
  return out.str();
}

// Marks, within [begin, end), the cells of column `col` whose value is the
// best (max or min) of the group; ties all marked; none when all equal.
void MarkBest(std::vector<Row>* rows, const std::vector<double>& values,
              size_t begin, size_t end, size_t col, bool larger_is_better,
              const std::vector<bool>& valid) {
  double best = larger_is_better ? -INFINITY : INFINITY;
  double worst = larger_is_better ? INFINITY : -INFINITY;
  int count = 0;
  for (size_t r = begin; r < end; ++r) {
    if (!valid[r])
      continue;
    ++count;
    best = larger_is_better ? std::max(best, values[r])
                            : std::min(best, values[r]);
    worst = larger_is_better ? std::min(worst, values[r])
                             : std::max(worst, values[r]);
  }
  if (count < 2 || best == worst) {
    return;
  }
  for (size_t r = begin; r < end; ++r) {
    if (valid[r] &&
        std::abs(values[r] - best) <= 1e-12 * std::max(1.0, std::abs(best))) {
      (*rows)[r][col].best = true;
    }
  }
}

// Whether any scenario of the report has terrain regions: then metres off
// the navigable set are worth a column (selective navigation).
bool HasTerrain(const Report& report) {
  const auto it = report.context.find("scenarios");
  if (it == report.context.end() || !it->is_object()) {
    return false;
  }
  for (const auto& [name, geometry] : it->items()) {
    const auto regions = geometry.find("regions");
    if (regions != geometry.end() && regions->is_array() && !regions->empty()) {
      return true;
    }
  }
  return false;
}

bool Shown(const MetricDef& m, const Report& report) {
  switch (m.column) {
    case Column::kCore:
      return true;
    case Column::kWithTerrain:
      return HasTerrain(report);
    case Column::kWhenPresent:
      return std::any_of(
          report.summary.begin(), report.summary.end(),
          [&](const SummaryRow& s) { return s.HasMetric(m.summary_key); });
    case Column::kNone:
      return false;
  }
  return false;
}

// A column of the long table after n and success: a metric of the metric
// table, a compute clock, or an outcome's count.
struct LongColumn {
  enum class Kind { kMetric, kComputeWall, kComputeCpu, kOutcome };
  Kind kind = Kind::kMetric;
  const MetricDef* metric = nullptr;  // kMetric.
  std::string outcome;                // kOutcome: its name in the report.
  std::string header;
};

bool AnyRowHas(const Report& report, std::string_view outcome) {
  for (const SummaryRow& s : report.summary) {
    for (const auto& [name, count] : s.outcomes) {
      if (name == outcome) {
        return true;
      }
    }
  }
  return false;
}

// A reader sees why episodes failed without the JSON: the outcomes of the
// outcome table the tables always count, those any row has, then any name
// the table lacks (a summary made by other code) under its own name.
std::vector<LongColumn> OutcomeColumns(const Report& report) {
  std::vector<LongColumn> columns;
  for (const OutcomeDef& o : kOutcomes) {
    if (o.always_counted || AnyRowHas(report, o.name)) {
      columns.push_back({LongColumn::Kind::kOutcome, nullptr,
                         std::string(o.name), std::string(o.label)});
    }
  }
  for (const SummaryRow& s : report.summary) {
    for (const auto& [name, count] : s.outcomes) {
      const bool listed =
          std::any_of(columns.begin(), columns.end(),
                      [&](const LongColumn& c) { return c.outcome == name; });
      if (FindOutcome(name) == nullptr && !listed) {
        std::string header = name;
        std::replace(header.begin(), header.end(), '_', ' ');
        columns.push_back({LongColumn::Kind::kOutcome, nullptr, name, header});
      }
    }
  }
  return columns;
}

// The core metrics, the compute column(s) of `compute`, the optional
// metrics this report has, then the outcome counts.
std::vector<LongColumn> Columns(const Report& report, ComputeColumns compute) {
  std::vector<LongColumn> columns;
  for (const MetricDef& m : EpisodeMetrics()) {
    if (m.column == Column::kCore) {
      columns.push_back(
          {LongColumn::Kind::kMetric, &m, "", std::string(m.header)});
    }
  }
  if (compute != ComputeColumns::kCpu) {
    columns.push_back({LongColumn::Kind::kComputeWall, nullptr, "",
                       "Compute wall p50/p95 ms"});
  }
  if (compute != ComputeColumns::kWall) {
    columns.push_back(
        {LongColumn::Kind::kComputeCpu, nullptr, "", "Compute CPU p50/p95 ms"});
  }
  for (const MetricDef& m : EpisodeMetrics()) {
    if (m.column != Column::kCore && Shown(m, report)) {
      columns.push_back(
          {LongColumn::Kind::kMetric, &m, "", std::string(m.header)});
    }
  }
  for (LongColumn& c : OutcomeColumns(report)) {
    columns.push_back(std::move(c));
  }
  return columns;
}

int OutcomeCount(const SummaryRow& s, const std::string& name) {
  for (const auto& [outcome, count] : s.outcomes) {
    if (outcome == name) {
      return count;
    }
  }
  return 0;
}

// Whether a row has a value to show (and to compare) for the metric.
bool HasValue(const MetricDef& m, const SummaryRow& s) {
  switch (m.pool) {
    case Pool::kMeanOverSuccess:
      return s.successes > 0;
    case Pool::kMeanOverCommon:
      return s.n_common > 0;
    default:
      return s.HasMetric(m.summary_key);
  }
}

Cell MetricCell(const MetricDef& m, const SummaryRow& s) {
  if (!HasValue(m, s)) {
    return {"-"};
  }
  const double value = s.Metric(m.summary_key);
  std::string text = m.decimals == 0 ? std::to_string(std::lround(value))
                                     : Fixed(value, m.decimals);
  if (m.pool == Pool::kMeanOverCommon) {
    text += " (" + std::to_string(s.n_common) + ")";
  }
  // With repeats, the pair-level interval (report/pair_estimates.h).
  if (const auto ci = s.metric_ci95.find(m.summary_key);
      ci != s.metric_ci95.end()) {
    text += " [" + Fixed(ci->second.first, m.decimals) + ", " +
            Fixed(ci->second.second, m.decimals) + "]";
  }
  return {text};
}

bool HasRepeats(const Report& report) {
  for (const SummaryRow& s : report.summary) {
    if (s.repeats > 1) {
      return true;
    }
  }
  return false;
}

// A cell of `column` for row `s`, with the value MarkBest compares and
// whether there is one.
struct ColumnValue {
  Cell cell;
  double value = 0.0;
  bool valid = true;
};

ColumnValue ValueOf(const LongColumn& column, const SummaryRow& s) {
  switch (column.kind) {
    case LongColumn::Kind::kMetric:
      return {MetricCell(*column.metric, s),
              s.Metric(column.metric->summary_key),
              HasValue(*column.metric, s)};
    case LongColumn::Kind::kComputeWall:
      return {{Fixed(s.compute_p50_ms, 3) + " / " + Fixed(s.compute_p95_ms, 3)},
              s.compute_p50_ms};
    case LongColumn::Kind::kComputeCpu:
      return {{Fixed(s.compute_cpu_p50_ms, 3) + " / " +
               Fixed(s.compute_cpu_p95_ms, 3)},
              s.compute_cpu_p50_ms};
    case LongColumn::Kind::kOutcome: {
      const int n = OutcomeCount(s, column.outcome);
      return {{std::to_string(n)}, static_cast<double>(n)};
    }
  }
  return {};
}

// Which way a column's best lies: +1 larger, -1 smaller, 0 not marked.
int BestDirection(const LongColumn& column) {
  switch (column.kind) {
    case LongColumn::Kind::kMetric:
      return column.metric->better == Better::kNone     ? 0
             : column.metric->better == Better::kHigher ? 1
                                                        : -1;
    case LongColumn::Kind::kComputeWall:
    case LongColumn::Kind::kComputeCpu:
      return -1;
    case LongColumn::Kind::kOutcome:
      return 0;  // Counts: the success rate already marks the best.
  }
  return 0;
}

std::string LongTable(const Report& report, TableFormat format,
                      ComputeColumns compute) {
  const std::vector<LongColumn> columns = Columns(report, compute);
  // With repeats: pairs x trials, and the share of pairs whose trials
  // ended differently, as the last column.
  const bool repeats = HasRepeats(report);
  std::vector<std::string> header = {
      "Scenario", "Planner", repeats ? "Pairs x K" : "n", "Success [95% CI]"};
  for (const LongColumn& c : columns) {
    header.push_back(c.header);
  }
  if (repeats) {
    header.emplace_back("Sensitivity");
  }
  std::vector<bool> numeric(header.size(), true);
  numeric[0] = numeric[1] = false;
  std::vector<Row> rows;
  // Per column: each row's value and whether it has one, for MarkBest.
  std::vector<std::vector<double>> values(header.size());
  std::vector<std::vector<bool>> valid(header.size());
  std::vector<size_t> starts;
  std::string scenario;
  for (const SummaryRow& s : report.summary) {
    if (s.scenario != scenario) {
      starts.push_back(rows.size());
      scenario = s.scenario;
    }
    Row row = {
        {s.scenario},
        {s.planner},
        {repeats ? std::to_string(s.pairs) + " x " + std::to_string(s.repeats)
                 : std::to_string(s.n)},
        {Fixed(s.success_rate, 2) + " [" + Fixed(s.success_ci95.first, 2) +
         ", " + Fixed(s.success_ci95.second, 2) + "]"}};
    values[3].push_back(s.success_rate);
    valid[3].push_back(true);
    for (size_t k = 0; k < columns.size(); ++k) {
      ColumnValue v = ValueOf(columns[k], s);
      row.push_back(std::move(v.cell));
      values[4 + k].push_back(v.value);
      valid[4 + k].push_back(v.valid);
    }
    if (repeats) {
      row.push_back({Fixed(s.sensitivity, 2)});
    }
    rows.push_back(std::move(row));
  }
  starts.push_back(rows.size());
  for (size_t g = 0; g + 1 < starts.size(); ++g) {
    MarkBest(&rows, values[3], starts[g], starts[g + 1], 3, true, valid[3]);
    for (size_t k = 0; k < columns.size(); ++k) {
      const int direction = BestDirection(columns[k]);
      if (direction != 0) {
        MarkBest(&rows, values[4 + k], starts[g], starts[g + 1], 4 + k,
                 direction > 0, valid[4 + k]);
      }
    }
  }
  starts.pop_back();
  return Render(header, rows, format, numeric, starts);
}

std::string WideTable(const Report& report, TableFormat format) {
  const std::vector<std::string> scenarios =
      SummaryOrder(report, &SummaryRow::scenario);
  const std::vector<std::string> planners =
      SummaryOrder(report, &SummaryRow::planner);
  std::map<std::pair<std::string, std::string>, const SummaryRow*> cell;
  for (const SummaryRow& s : report.summary) {
    cell[{s.planner, s.scenario}] = &s;
  }
  std::vector<std::string> header = {"Planner"};
  std::vector<bool> numeric = {false};
  for (const std::string& s : scenarios) {
    header.push_back(s + " success");
    header.push_back(s + " SPL");
    numeric.push_back(true);
    numeric.push_back(true);
  }
  std::vector<Row> rows;
  std::vector<std::vector<double>> values(header.size());
  std::vector<std::vector<bool>> valid(header.size());
  for (const std::string& p : planners) {
    Row row = {{p}};
    for (size_t k = 0; k < scenarios.size(); ++k) {
      const auto it = cell.find({p, scenarios[k]});
      if (it == cell.end()) {
        row.push_back({"-"});
        row.push_back({"-"});
        values[1 + 2 * k].push_back(0);
        values[2 + 2 * k].push_back(0);
        valid[1 + 2 * k].push_back(false);
        valid[2 + 2 * k].push_back(false);
        continue;
      }
      const SummaryRow& s = *it->second;
      row.push_back(
          {Fixed(s.success_rate, 2) + " (" + std::to_string(s.n) + ")"});
      row.push_back({Fixed(s.Metric("spl"), 3)});
      values[1 + 2 * k].push_back(s.success_rate);
      values[2 + 2 * k].push_back(s.Metric("spl"));
      valid[1 + 2 * k].push_back(true);
      valid[2 + 2 * k].push_back(true);
    }
    rows.push_back(std::move(row));
  }
  for (size_t c = 1; c < header.size(); ++c) {
    MarkBest(&rows, values[c], 0, rows.size(), c, true, valid[c]);
  }
  return Render(header, rows, format, numeric, {});
}

bool ComparesRepeats(const Report& report) {
  for (const Comparison& c : report.comparisons) {
    if (c.repeats > 1) {
      return true;
    }
  }
  return false;
}

// With repeats the counts are of trials, and the test of record is the
// pair-level one in the last two columns.
std::string TestsTable(const Report& report, TableFormat format) {
  const bool repeats = ComparesRepeats(report);
  std::vector<std::string> header = {
      "Scenario",  "A vs B",    repeats ? "Trials" : "Pairs", "A only / B only",
      "McNemar p", "Both done", "Path A-B median m",          "Wilcoxon p"};
  if (repeats) {
    header.insert(header.end(), {"Pair success A-B", "Permutation p",
                                 "Pair path A-B m", "Path permutation p"});
  }
  std::vector<bool> numeric(header.size(), true);
  numeric[0] = numeric[1] = false;
  std::vector<Row> rows;
  std::vector<size_t> starts;
  std::string scenario;
  for (const Comparison& c : report.comparisons) {
    if (c.scenario != scenario) {
      starts.push_back(rows.size());
      scenario = c.scenario;
    }
    rows.push_back(
        {{c.scenario},
         {c.a + " vs " + c.b},
         {std::to_string(c.n_pairs)},
         {std::to_string(c.a_only) + " / " + std::to_string(c.b_only)},
         {PValue(c.mcnemar_p)},
         {std::to_string(c.n_common)},
         {c.n_common > 0 ? Fixed(c.path_median_diff_m, 2) : "-"},
         {c.n_common > 0 ? PValue(c.wilcoxon_p) : "-"}});
    if (repeats) {
      rows.back().push_back({Fixed(c.pair_success_diff, 3) + " (" +
                             std::to_string(c.tested_pairs) + ")"});
      rows.back().push_back({PValue(c.permutation_p)});
      rows.back().push_back({c.path_pairs > 0
                                 ? Fixed(c.pair_path_diff_m, 2) + " (" +
                                       std::to_string(c.path_pairs) + ")"
                                 : "-"});
      rows.back().push_back(
          {c.path_pairs > 0 ? PValue(c.pair_path_permutation_p) : "-"});
    }
  }
  return Render(header, rows, format, numeric, starts);
}

}  // namespace

std::string FormatTables(const Report& report, TableFormat format,
                         TableLayout layout, ComputeColumns compute) {
  std::string out = layout == TableLayout::kLong
                        ? LongTable(report, format, compute)
                        : WideTable(report, format);
  if (!report.comparisons.empty()) {
    out += format == TableFormat::kCsv ? "\n" : "\n";
    if (format == TableFormat::kHtml) {
      out +=
          "<h2>Paired tests</h2>\n<p>McNemar's exact test on success, "
          "Wilcoxon's signed-rank test on path length over the pairs both "
          "completed" +
          std::string(ComparesRepeats(report)
                          ? "; with repeats the tests of record are the "
                            "paired sign-flip permutation tests on per-pair "
                            "success probabilities and on per-pair mean path "
                            "lengths (last columns)"
                          : "") +
          ".</p>\n";
    }
    if (format == TableFormat::kMarkdown) {
      out +=
          "Paired tests (McNemar exact on success, Wilcoxon signed-rank on "
          "path length over the pairs both completed):\n\n";
      if (ComparesRepeats(report)) {
        out +=
            "With repeats, McNemar and Wilcoxon count trials, which are not "
            "independent; the tests of record are the paired sign-flip "
            "permutation tests on the pairs (last columns): on per-pair "
            "success probabilities, and on per-pair mean path lengths over "
            "the trials each completed (the pairs both completed at least "
            "once): the mean difference over the pairs (their number), and "
            "p.\n\n";
      }
    }
    out += TestsTable(report, format);
  }
  return out;
}

Report CombineReports(const std::vector<Report>& reports,
                      const std::vector<std::string>& labels) {
  std::map<std::string, int> seen;
  for (const Report& r : reports) {
    std::set<std::string> mine;
    for (const EpisodeResult& e : r.episodes)
      mine.insert(e.planner);
    for (const std::string& p : mine)
      ++seen[p];
  }
  Report out;
  if (!reports.empty()) {
    out.context = reports.front().context;
    out.context.erase("order");
  }
  for (size_t i = 0; i < reports.size(); ++i) {
    for (EpisodeResult e : reports[i].episodes) {
      if (seen[e.planner] > 1) {
        e.planner += "@" + labels[i];
      }
      out.episodes.push_back(std::move(e));
    }
  }
  Summarize(&out);
  return out;
}

}  // namespace povbench
