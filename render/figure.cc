#include "render/figure.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "render/cairo_canvas.h"
#include "render/raster_canvas.h"

namespace povbench {

namespace {

struct Extension {
  const char* name;
  FigureFormat format;
};

constexpr Extension kExtensions[] = {{".png", FigureFormat::kPng},
                                     {".jpg", FigureFormat::kJpg},
                                     {".jpeg", FigureFormat::kJpg},
                                     {".svg", FigureFormat::kSvg},
                                     {".pdf", FigureFormat::kPdf}};

bool IsVector(FigureFormat format) {
  return format == FigureFormat::kSvg || format == FigureFormat::kPdf;
}

VectorFormat VectorFormatOf(FigureFormat format) {
  return format == FigureFormat::kSvg ? VectorFormat::kSvg : VectorFormat::kPdf;
}

std::string Encode(const cv::Mat& image, FigureFormat format) {
  std::vector<uchar> bytes;
  if (!cv::imencode(format == FigureFormat::kPng ? ".png" : ".jpg", image,
                    bytes)) {
    throw std::runtime_error("OpenCV could not encode the image");
  }
  return {bytes.begin(), bytes.end()};
}

}  // namespace

std::optional<FigureFormat> FigureFormatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const Extension& e : kExtensions) {
    if (ext == e.name) {
      return e.format;
    }
  }
  return std::nullopt;
}

std::string FigureExtensions() {
  return ".png, .jpg, .svg or .pdf";
}

std::unique_ptr<TextMetrics> FigureTextMetrics(FigureFormat format) {
  if (IsVector(format)) {
    // A canvas never finished measures as the one that will draw.
    return std::make_unique<CairoCanvas>(VectorFormatOf(format),
                                         cv::Size(1, 1));
  }
  return std::make_unique<RasterTextMetrics>();
}

std::string DrawFigure(FigureFormat format, cv::Size size,
                       const std::function<void(Canvas&)>& draw) {
  if (IsVector(format)) {
    CairoCanvas canvas(VectorFormatOf(format), size);
    canvas.FillRect(cv::Rect2d(0, 0, size.width, size.height), {255, 255, 255});
    draw(canvas);
    return canvas.Finish();
  }
  RasterCanvas canvas(size, {255, 255, 255});
  draw(canvas);
  return Encode(canvas.image(), format);
}

}  // namespace povbench
