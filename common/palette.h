#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace povbench {

// The colours of povbench's pictures, once: the renders (render/) use them
// as they are, the HTML page gets them in its data (report/html_page.cc)
// and Python (scripts/plot_report.py) from povbench.palette(). Class
// colours are not here: they are the semantic classes' own
// (world/scenario/semantic_classes.cc), and reports carry them in
// context.classes.

struct Rgb {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
};

// The i-th planner's colour, modulo the size: Okabe-Ito (colour-blind
// safe), then Tol's muted colours for the ninth planner on.
inline constexpr std::array<Rgb, 12> kTrackPalette = {{
    {0, 114, 178},    // blue
    {213, 94, 0},     // vermillion
    {0, 158, 115},    // bluish green
    {204, 121, 167},  // reddish purple
    {230, 159, 0},    // orange
    {86, 180, 233},   // sky blue
    {240, 228, 66},   // yellow
    {0, 0, 0},        // black
    {153, 153, 153},  // grey
    {136, 34, 85},    // wine
    {68, 170, 153},   // teal
    {51, 34, 136},    // indigo
}};

inline constexpr Rgb kStartColour{0, 160, 0};
inline constexpr Rgb kGoalColour{220, 0, 0};
inline constexpr Rgb kMovingPathColour{90, 90, 90};
// A track that failed, where a figure shows success by colour.
inline constexpr Rgb kFailedTrackColour{136, 136, 136};

inline const Rgb& TrackRgb(size_t i) {
  return kTrackPalette[i % kTrackPalette.size()];
}

// "#rrggbb", for the page and Python.
std::string HexColour(const Rgb& c);

}  // namespace povbench
