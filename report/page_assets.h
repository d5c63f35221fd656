#pragma once

namespace povbench {

// The results page's script and style, report/assets/page.js and
// page.css as they were at build time (cmake/embed_text.cmake).
extern const char kPageScript[];
extern const char kPageStyle[];

}  // namespace povbench
