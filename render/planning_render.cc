#include "render/planning_render.h"

#include "render/planning_panel.h"
#include "render/planning_snapshot.h"
#include "render/raster_canvas.h"

namespace povbench {

cv::Mat RenderPlanningImage(const cv::Mat& labels, const Observation& obs,
                            const PlannerTrace& trace) {
  const PlanningSnapshot snapshot(labels, obs, trace);
  const cv::Size size =
      PlanningPanelSize(snapshot, PanelStyle(), RasterTextMetrics());
  RasterCanvas canvas(size, {30, 30, 30});
  DrawPlanningPanel(canvas, cv::Rect2d(0, 0, size.width, size.height),
                    snapshot);
  return canvas.image();
}

}  // namespace povbench
