# Pictures: label images with legends, top-down maps with trajectories,
# planning panels with a planner's trace, laser scans, video frames' layout;
# drawn once on a canvas (canvas.h) that is OpenCV's raster (PNG, JPEG,
# video frames) or Cairo's SVG and PDF surfaces (Debian's libcairo2-dev,
# through pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf)

add_library(povbench_render
  body_view.cc
  cairo_canvas.cc
  figure.cc
  frame_layout.cc
  label_image.cc
  laser_render.cc
  map_bounds.cc
  map_legend.cc
  map_render.cc
  map_style.cc
  planning_panel.cc
  planning_render.cc
  planning_snapshot.cc
  raster_canvas.cc
  trace_text.cc)
target_include_directories(povbench_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povbench_render PUBLIC povbench_world
  povbench_planner_api opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE PkgConfig::CAIRO)
