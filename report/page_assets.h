#pragma once

namespace povbench {

// The results page's scripts and style, report/assets/page.js (tables,
// episodes, map and replay), plots.js (box plots, figure fitting) and
// page.css as they were at build time (cmake/embed_text.cmake).
extern const char kPageScript[];
extern const char kPlotScript[];
extern const char kPageStyle[];

}  // namespace povbench
