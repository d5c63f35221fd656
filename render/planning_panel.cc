#include "render/planning_panel.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "render/body_view.h"
#include "render/label_image.h"
#include "render/trace_text.h"

namespace povbench {

namespace {

constexpr double kSmallestText = 13.5;
// px at the smallest text (unit 1).
constexpr double kRowHeight = 20.0;
constexpr double kMarkWidth = 24.0;  // The mark and the gap after it.
constexpr double kEntryGap = 16.0;   // After a name.
constexpr int kMinRows = 3;          // Panels of one episode keep one layout.
const Rgb kLegendBackground{30, 30, 30};
const Rgb kWhite{255, 255, 255};

Rgb FromTrace(const TraceColor& c) {
  return {c.r, c.g, c.b};
}

std::vector<TraceLegendEntry> Entries(const PlanningSnapshot& s) {
  std::vector<TraceLegendEntry> entries = TraceLegendEntries(s.trace());
  if (s.has_base()) {
    entries.push_back({"light: navigable, dark: not", {150, 150, 150}, false});
  }
  if (!s.has_camera()) {
    const auto own = BodyViewLegend(s);
    entries.insert(entries.end(), own.begin(), own.end());
  }
  return entries;
}

double LegendTextSize(double text_size) {
  return text_size * 0.42 / 0.45;
}

// Entries a row holds: as many columns as the longest name allows.
int PerRow(const std::vector<TraceLegendEntry>& entries, double width,
           double text_size, const TextMetrics& metrics) {
  const double u = text_size / kSmallestText;
  double widest = 0.0;
  for (const TraceLegendEntry& e : entries) {
    widest =
        std::max(widest, metrics.TextWidth(e.name, LegendTextSize(text_size)));
  }
  const double column = (8.0 + kMarkWidth + kEntryGap) * u + widest;
  return std::max(1, static_cast<int>(width / column));
}

int LegendRows(const std::vector<TraceLegendEntry>& entries, double width,
               double text_size, const TextMetrics& metrics) {
  const size_t per_row = PerRow(entries, width, text_size, metrics);
  return std::max(kMinRows,
                  static_cast<int>((entries.size() + per_row - 1) / per_row));
}

double LegendHeight(int rows, double unit) {
  return (rows * kRowHeight + 6.0) * unit;
}

// Navigable pixels light grey, the rest dark.
cv::Mat Shaded(const cv::Mat& base, cv::Size size) {
  if (base.empty()) {
    return cv::Mat(size, CV_8UC3, cv::Scalar(40, 40, 40));
  }
  cv::Mat shaded, bgr;
  base.convertTo(shaded, CV_8U, 150.0 / 255.0, 60.0);
  cv::cvtColor(shaded, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// The trace's image-frame marks over an image of `image` px drawn in
// `where`.
void DrawImageTrace(Canvas& canvas, const cv::Rect2d& where, cv::Size image,
                    const PlannerTrace& trace) {
  const double k = where.width / image.width;
  const auto to = [&](const Eigen::Vector2d& p) {
    return cv::Point2d(where.x + p.x() * k, where.y + p.y() * k);
  };
  canvas.Clip(where);
  for (const TracePolyline& line : trace.lines) {
    if (line.frame != TraceFrame::kImage) {
      continue;
    }
    std::vector<cv::Point2d> points;
    for (const Eigen::Vector2d& p : line.points) {
      points.push_back(to(p));
    }
    const Rgb colour = std::isnan(line.score) ? FromTrace(line.color)
                                              : ScoreColour(line.score);
    canvas.Polyline(points, false, {colour, std::max(1.0, line.thickness * k)});
  }
  for (const TracePoint& p : trace.points) {
    if (p.frame == TraceFrame::kImage) {
      canvas.Disc(to(p.point), p.radius * k, FromTrace(p.color));
    }
  }
  canvas.ResetClip();
}

// The notes and scalars, top left of the planner's image, within `area`
// (the panel's images: a small panel cuts them at its edge).
void DrawTraceText(Canvas& canvas, const cv::Rect2d& area,
                   const cv::Point2d& top_left, const PlannerTrace& trace,
                   double text_size) {
  const double u = text_size / kSmallestText;
  canvas.Clip(area);
  double y = top_left.y + 18.0 * u;
  for (const auto& [key, value] : trace.notes) {
    canvas.Text({top_left.x + 8.0 * u, y}, key + ": " + value,
                {15.0 * u, kWhite, Rgb{0, 0, 0}});
    y += 18.0 * u;
  }
  for (const auto& [key, value] : trace.scalars) {
    canvas.Text({top_left.x + 8.0 * u, y}, ScalarText(key, value),
                {text_size, kWhite, Rgb{0, 0, 0}});
    y += 16.0 * u;
  }
  canvas.ResetClip();
}

void DrawLegend(Canvas& canvas, const cv::Rect2d& strip,
                const std::vector<TraceLegendEntry>& entries,
                double text_size) {
  const double u = text_size / kSmallestText;
  canvas.FillRect(strip, kLegendBackground);
  const int per_row = PerRow(entries, strip.width, text_size, canvas);
  const double column = strip.width / per_row;
  // A name longer than a narrow panel is cut at its edge, not drawn over
  // its neighbour.
  canvas.Clip(strip);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double x = strip.x + 8.0 * u + (i % per_row) * column;
    const double y = strip.y + (14.0 + (i / per_row) * kRowHeight) * u;
    const cv::Point2d mark(x, y - 4.0 * u);
    if (entries[i].line) {
      canvas.Line(mark, mark + cv::Point2d(18.0 * u, 0.0),
                  {entries[i].colour, 2.0 * u});
    } else {
      canvas.Disc(mark + cv::Point2d(9.0 * u, 0.0), 5.0 * u, entries[i].colour);
    }
    canvas.Text({x + kMarkWidth * u, y}, entries[i].name,
                {LegendTextSize(text_size), kWhite});
  }
  canvas.ResetClip();
}

// Where the two images go in `area`, their aspect kept: side by side or
// stacked, whichever is larger, centred.
struct ImagePlaces {
  cv::Rect2d left, right;
};

ImagePlaces PlaceImages(const cv::Rect2d& area, cv::Size image) {
  const double side =
      std::min(area.width / (2.0 * image.width), area.height / image.height);
  const double stacked =
      std::min(area.width / image.width, area.height / (2.0 * image.height));
  const double k = std::max(0.0, std::max(side, stacked));
  const cv::Size2d shown(image.width * k, image.height * k);
  const cv::Point2d step = side >= stacked ? cv::Point2d(shown.width, 0.0)
                                           : cv::Point2d(0.0, shown.height);
  const cv::Point2d at(area.x + 0.5 * (area.width - shown.width - step.x),
                       area.y + 0.5 * (area.height - shown.height - step.y));
  return {cv::Rect2d(at, shown), cv::Rect2d(at + step, shown)};
}

// The images' part of a panel in `where`: what the legend leaves.
cv::Rect2d ImagesArea(const cv::Rect2d& where,
                      const std::vector<TraceLegendEntry>& entries,
                      double text_size, const TextMetrics& metrics) {
  const double legend_h =
      LegendHeight(LegendRows(entries, where.width, text_size, metrics),
                   text_size / kSmallestText);
  return {where.x, where.y, where.width,
          std::max(1.0, where.height - legend_h)};
}

// The two images (or the top-down view) in `area`.
void DrawImages(Canvas& canvas, const cv::Rect2d& area,
                const PlanningSnapshot& s, double text_size) {
  const cv::Size image = s.image_size();
  const auto [left, right] = PlaceImages(area, image);
  const double u = text_size / kSmallestText;
  if (!s.has_camera()) {
    DrawBodyView(canvas, left | right, s, u);
    // Under the panel's title, which sits over the top left.
    DrawTraceText(canvas, area, left.tl() + cv::Point2d(0.0, 24.0 * u),
                  s.trace(), text_size);
    return;
  }
  const cv::Mat labels = s.labels();
  if (labels.empty()) {
    canvas.FillRect(left, {40, 40, 40});
  } else {
    canvas.Image(ColorizeLabels(labels), left);
  }
  canvas.Image(Shaded(s.base(), image), right);
  DrawImageTrace(canvas, right, image, s.trace());
  DrawTraceText(canvas, area, right.tl(), s.trace(), text_size);
}

}  // namespace

cv::Size PlanningPanelSize(const PlanningSnapshot& s, const PanelStyle& style,
                           const TextMetrics& metrics, bool stacked) {
  const double u = style.text_size / kSmallestText;
  const cv::Size image = s.image_size();
  const cv::Size images = stacked ? cv::Size(image.width, 2 * image.height)
                                  : cv::Size(2 * image.width, image.height);
  const int rows =
      LegendRows(Entries(s), images.width, style.text_size, metrics);
  return {images.width,
          images.height + static_cast<int>(std::lround(LegendHeight(rows, u)))};
}

double PlanningImagesArea(const PlanningSnapshot& s, cv::Size2d cell,
                          const PanelStyle& style, const TextMetrics& metrics) {
  const cv::Rect2d area = ImagesArea(cv::Rect2d(cv::Point2d(), cell),
                                     Entries(s), style.text_size, metrics);
  return 2.0 * PlaceImages(area, s.image_size()).left.area();
}

void DrawPlanningPanel(Canvas& canvas, const cv::Rect2d& where,
                       const PlanningSnapshot& s, const PanelStyle& style) {
  const double u = style.text_size / kSmallestText;
  const std::vector<TraceLegendEntry> entries = Entries(s);
  const cv::Rect2d images = ImagesArea(where, entries, style.text_size, canvas);
  canvas.FillRect(images, kLegendBackground);
  DrawImages(canvas, images, s, style.text_size);
  DrawLegend(canvas,
             {where.x, images.y + images.height, where.width,
              where.height - images.height},
             entries, style.text_size);
  if (!style.title.empty()) {
    canvas.Text({where.x + 8.0 * u, where.y + 22.0 * u}, style.title,
                {18.0 * u, kWhite, Rgb{0, 0, 0}});
  }
}

}  // namespace povbench
