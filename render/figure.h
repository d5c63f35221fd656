#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "render/canvas.h"

namespace povbench {

// The files a picture can be written to, by their extension: raster
// (OpenCV) or vector (Cairo).
enum class FigureFormat { kPng, kJpg, kSvg, kPdf };

// The format a file name's extension names (case-insensitive; .jpeg is
// .jpg), or nullopt.
std::optional<FigureFormat> FigureFormatOf(const std::string& path);

// The extensions FigureFormatOf knows, for messages: ".png, .jpg, .svg or
// .pdf".
std::string FigureExtensions();

// Text as a canvas of `format` measures it.
std::unique_ptr<TextMetrics> FigureTextMetrics(FigureFormat format);

// Draws on a canvas of `size` pixels (white) in `format` and returns the
// file's bytes. Throws std::runtime_error when encoding fails.
std::string DrawFigure(FigureFormat format, cv::Size size,
                       const std::function<void(Canvas&)>& draw);

}  // namespace povbench
