// Maps drawn on Cairo's SVG and PDF surfaces (render/cairo_canvas.h): the
// file holds what the raster map shows, as vector paths and glyphs.
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/figure.h"
#include "render/map_render.h"
#include "test/test_support.h"

namespace povbench {
namespace {

Scenario TestArena() {
  nlohmann::json j = testing::EmptyArena(20.0, 10.0);
  j["obstacles"] = {{{"shape", "circle"},
                     {"center", {12.0, 4.0}},
                     {"radius", 0.6},
                     {"height", 3},
                     {"class", "tree"}}};
  return testing::ScenarioFromJson(j.dump());
}

const std::vector<MapTrack> kTracks = {
    {"alpha (success)", {{2, 2, 0}, {5, 2, 0}, {8, 3, 0.3}}, TrackColour(0)},
    {"beta (collision)",
     {{2, 2, 0}, {4, 4, 1.0}, {5, 6.5, 1.1}, {7, 8, 1.2}},
     TrackColour(1),
     true}};

std::string Figure(FigureFormat format, MapStyle style = MapStyle()) {
  const Scenario s = TestArena();
  const auto metrics = FigureTextMetrics(format);
  const MapFigure map(s, {2, 2, 0}, {18, 8}, kTracks, style, *metrics);
  return DrawFigure(format, map.size(),
                    [&](Canvas& canvas) { map.Draw(canvas); });
}

// Cairo's SVG colour: "rgb(0%,44.705882%,69.803922%)", each channel as
// %f without its trailing zeros.
std::string SvgRgb(const Rgb& c) {
  const auto percent = [](uint8_t v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%f", v / 255.0 * 100.0);
    std::string s = text;
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') {
      s.pop_back();
    }
    return s + "%";
  };
  return "rgb(" + percent(c.r) + "," + percent(c.g) + "," + percent(c.b) + ")";
}

int Count(const std::string& text, const std::regex& pattern) {
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), pattern),
                    std::sregex_iterator()));
}

TEST(VectorFigure, SvgMapHasOnePathPerTrackWithItsPoses) {
  const std::string svg = Figure(FigureFormat::kSvg);
  ASSERT_EQ(svg.rfind("<?xml", 0), 0u) << svg.substr(0, 100);
  EXPECT_NE(svg.find("width=\"460px\""), std::string::npos);
  for (const MapTrack& t : kTracks) {
    // The trajectory is the one stroke 2 px wide in the track's colour
    // (its end's footprint is 1 px, its legend line 3 px, a failed end's
    // cross two 2 px lines of two points), with a point per pose (Cairo
    // merges collinear segments: no three poses here are in a line).
    const std::regex path(
        "<path style=\"fill:none;stroke-width:2;[^\"]*stroke:" +
        std::regex_replace(SvgRgb(t.colour), std::regex("[().%]"), "\\$&") +
        ";[^\"]*\" d=\"M [^\"]*\"");
    std::vector<std::string> d;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path);
         it != std::sregex_iterator(); ++it) {
      const std::string p = it->str();
      d.push_back(p.substr(p.find(" d=\"")));
    }
    const size_t expected_lines = t.failed ? 3 : 1;
    ASSERT_EQ(d.size(), expected_lines) << t.label;
    EXPECT_EQ(Count(d.front(), std::regex("[ML] ")), t.poses.size())
        << t.label << d.front();
  }
}

// Cairo writes text as glyph outlines (<symbol id="glyphF-N">), used once
// per character in the order drawn, numbered per font size in the order
// of their first use: the legend's text is there when the uses decode to
// it character for character.
TEST(VectorFigure, SvgMapHasTheLegendsTextAsGlyphs) {
  MapStyle style;
  style.title = "map";
  const std::string svg = Figure(FigureFormat::kSvg, style);
  std::vector<std::pair<int, int>> uses;  // (font, glyph) in drawing order.
  const std::regex use("<use xlink:href=\"#glyph(\\d+)-(\\d+)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), use);
       it != std::sregex_iterator(); ++it) {
    uses.emplace_back(std::stoi((*it)[1]), std::stoi((*it)[2]));
  }
  // What MapFigure draws: the scale bar's label and the legend at one
  // size, then the title at another.
  const std::vector<std::string> legend = {
      "5 m", "start", "goal (success radius)", "alpha (success)",
      "beta (collision)"};
  std::string drawn;
  for (const std::string& s : legend) {
    drawn += s;
  }
  const std::string all = drawn + style.title;
  ASSERT_EQ(uses.size(), all.size());
  // Each font's glyphs are numbered from 1 in the order of their
  // characters' first use.
  std::map<int, std::map<char, int>> ids;
  for (size_t i = 0; i < uses.size(); ++i) {
    const int font = i < drawn.size() ? uses.front().first : uses.back().first;
    EXPECT_EQ(uses[i].first, font) << "character " << i;
    std::map<char, int>& of_font = ids[font];
    if (!of_font.count(all[i])) {
      const int id = static_cast<int>(of_font.size()) + 1;
      of_font[all[i]] = id;
    }
    EXPECT_EQ(uses[i].second, of_font[all[i]])
        << "character " << i << " '" << all[i] << "'";
  }
  EXPECT_NE(uses.front().first, uses.back().first);  // Two text sizes.
}

TEST(VectorFigure, PdfIsOnePageOfTheMapsSizeInPoints) {
  const std::string pdf = Figure(FigureFormat::kPdf);
  ASSERT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
  // 20 m x 10 m at 20 px/m and 30 px of margin, the legend's lines below
  // as laid out for Cairo's text: one pixel, one point.
  const cv::Size size =
      MapFigure(TestArena(), {2, 2, 0}, {18, 8}, kTracks, MapStyle(),
                *FigureTextMetrics(FigureFormat::kPdf))
          .size();
  EXPECT_EQ(size.width, 460);
  EXPECT_NE(
      pdf.find("/MediaBox [ 0 0 460 " + std::to_string(size.height) + " ]"),
      std::string::npos);
  EXPECT_EQ(Count(pdf, std::regex("/Type /Page\\b")), 1);
}

TEST(VectorFigure, ExtensionsPickTheFormat) {
  EXPECT_EQ(FigureFormatOf("a/b.svg"), FigureFormat::kSvg);
  EXPECT_EQ(FigureFormatOf("B.PDF"), FigureFormat::kPdf);
  EXPECT_EQ(FigureFormatOf("c.jpeg"), FigureFormat::kJpg);
  EXPECT_EQ(FigureFormatOf("d.png"), FigureFormat::kPng);
  EXPECT_FALSE(FigureFormatOf("e.gif").has_value());
  EXPECT_FALSE(FigureFormatOf("svg").has_value());
  const std::string png = Figure(FigureFormat::kPng);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace povbench
