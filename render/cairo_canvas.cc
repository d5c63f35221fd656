#include "render/cairo_canvas.h"

#include <cmath>
#include <stdexcept>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

namespace povbench {

namespace {

// Cairo's stream callback: appends to the canvas's bytes.
cairo_status_t Append(void* closure, const unsigned char* data,
                      unsigned int length) {
  static_cast<std::string*>(closure)->append(
      reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

cairo_surface_t* NewSurface(VectorFormat format, cv::Size size,
                            std::string* bytes) {
  if (format == VectorFormat::kPdf) {
    return cairo_pdf_surface_create_for_stream(Append, bytes, size.width,
                                               size.height);
  }
  cairo_surface_t* svg = cairo_svg_surface_create_for_stream(
      Append, bytes, size.width, size.height);
  // Pixels, as the raster renders of the same drawing (Cairo's default is
  // points).
  cairo_svg_surface_set_document_unit(svg, CAIRO_SVG_UNIT_PX);
  return svg;
}

}  // namespace

CairoCanvas::CairoCanvas(VectorFormat format, cv::Size size)
    : size_(size),
      surface_(NewSurface(format, size, &bytes_)),
      cr_(cairo_create(surface_)) {
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         CAIRO_FONT_WEIGHT_NORMAL);
  // Outlines in the file's units: no hinting to the pixel grid of a
  // screen the file is never drawn on.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr_, options);
  cairo_font_options_destroy(options);
}

CairoCanvas::~CairoCanvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(surface_);
}

std::string CairoCanvas::Finish() {
  cairo_surface_finish(surface_);
  const cairo_status_t status = cairo_surface_status(surface_);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo: ") +
                             cairo_status_to_string(status));
  }
  return std::move(bytes_);
}

void CairoCanvas::SetColour(const Rgb& c) {
  cairo_set_source_rgb(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void CairoCanvas::SetStroke(const Stroke& stroke) {
  SetColour(stroke.colour);
  cairo_set_line_width(cr_, stroke.width);
  if (stroke.dash > 0.0) {
    cairo_set_dash(cr_, &stroke.dash, 1, 0.0);
  } else {
    cairo_set_dash(cr_, nullptr, 0, 0.0);
  }
}

void CairoCanvas::SetFont(double size) const {
  cairo_set_font_size(cr_, size);
}

void CairoCanvas::Path(const std::vector<cv::Point2d>& points, bool closed) {
  cairo_new_path(cr_);
  for (const cv::Point2d& p : points) {
    cairo_line_to(cr_, p.x, p.y);
  }
  if (closed) {
    cairo_close_path(cr_);
  }
}

double CairoCanvas::TextWidth(const std::string& text, double size) const {
  SetFont(size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  return extents.x_advance;
}

void CairoCanvas::Polyline(const std::vector<cv::Point2d>& points, bool closed,
                           const Stroke& stroke) {
  if (points.size() < 2) {
    return;
  }
  Path(points, closed);
  SetStroke(stroke);
  cairo_stroke(cr_);
}

void CairoCanvas::Polygon(const std::vector<cv::Point2d>& points,
                          const Rgb& fill) {
  if (points.size() < 3) {
    return;
  }
  Path(points, true);
  SetColour(fill);
  cairo_fill(cr_);
}

void CairoCanvas::Disc(const cv::Point2d& centre, double radius,
                       const Rgb& fill) {
  cairo_new_path(cr_);
  cairo_arc(cr_, centre.x, centre.y, radius, 0.0, 2.0 * M_PI);
  SetColour(fill);
  cairo_fill(cr_);
}

void CairoCanvas::Circle(const cv::Point2d& centre, double radius,
                         const Stroke& stroke) {
  cairo_new_path(cr_);
  cairo_arc(cr_, centre.x, centre.y, radius, 0.0, 2.0 * M_PI);
  SetStroke(stroke);
  cairo_stroke(cr_);
}

void CairoCanvas::Text(const cv::Point2d& at, const std::string& text,
                       const TextStyle& style) {
  SetFont(style.size);
  cairo_new_path(cr_);
  cairo_move_to(cr_, at.x, at.y);
  if (style.halo) {
    // The outline under the glyphs, then the glyphs.
    cairo_text_path(cr_, text.c_str());
    SetStroke({*style.halo, std::max(2.0, style.size / 6.0)});
    cairo_stroke(cr_);
    cairo_move_to(cr_, at.x, at.y);
  }
  SetColour(style.colour);
  cairo_show_text(cr_, text.c_str());
}

void CairoCanvas::Clip(const cv::Rect2d& r) {
  cairo_reset_clip(cr_);
  cairo_new_path(cr_);
  cairo_rectangle(cr_, r.x, r.y, r.width, r.height);
  cairo_clip(cr_);
}

void CairoCanvas::ResetClip() {
  cairo_reset_clip(cr_);
}

void CairoCanvas::Image(const cv::Mat& bgr, const cv::Rect2d& where) {
  if (bgr.empty() || where.width <= 0 || where.height <= 0) {
    return;
  }
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, bgr.cols, bgr.rows);
  cairo_surface_flush(image);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int v = 0; v < bgr.rows; ++v) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(v);
    uint32_t* out = reinterpret_cast<uint32_t*>(data + v * stride);
    for (int u = 0; u < bgr.cols; ++u) {
      out[u] =
          (uint32_t{row[u][2]} << 16) | (uint32_t{row[u][1]} << 8) | row[u][0];
    }
  }
  cairo_surface_mark_dirty(image);
  cairo_save(cr_);
  cairo_translate(cr_, where.x, where.y);
  cairo_scale(cr_, where.width / bgr.cols, where.height / bgr.rows);
  cairo_set_source_surface(cr_, image, 0.0, 0.0);
  cairo_rectangle(cr_, 0.0, 0.0, bgr.cols, bgr.rows);
  cairo_fill(cr_);
  cairo_restore(cr_);
  cairo_surface_destroy(image);
}

}  // namespace povbench
