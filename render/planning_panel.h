#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "render/canvas.h"
#include "render/planning_snapshot.h"

namespace povbench {

struct PanelStyle {
  // Over the top left, e.g. "povnav  t = 4.2 s" (empty: none).
  std::string title;
  // px; the legend's rows and every mark grow with it (13.5: the smallest,
  // the size of a panel at the camera's resolution).
  double text_size = 13.5;
};

// The natural size of a tick's panel: two camera images side by side (or
// `stacked`, one above the other) and a legend strip of at least three
// rows under them, its text measured by `metrics` (a canvas's kind).
cv::Size PlanningPanelSize(const PlanningSnapshot& snapshot,
                           const PanelStyle& style, const TextMetrics& metrics,
                           bool stacked = false);

// The area (px^2) the images of a panel drawn in a cell of `cell` px get,
// what the legend leaves of it: what a video's layout makes large.
double PlanningImagesArea(const PlanningSnapshot& snapshot, cv::Size2d cell,
                          const PanelStyle& style, const TextMetrics& metrics);

// The planning panel of one tick in `where`: with a camera, its label
// view beside the planner's own image (POVNav's navigability image) or
// the mask, shaded, with the trace drawn over it (horizon, POG, Pareto set,
// HOG, path and safe boundaries for POVNav; candidate arcs by score for
// i-DWA) and its notes and scalars with their units; without one, a
// top-down view of what the planner was given (render/body_view.h). A
// legend naming every mark below, the title over the top left. The images
// keep their aspect ratio, centred, side by side or one above the other,
// whichever shows them larger in `where`.
void DrawPlanningPanel(Canvas& canvas, const cv::Rect2d& where,
                       const PlanningSnapshot& snapshot,
                       const PanelStyle& style = PanelStyle());

}  // namespace povbench
