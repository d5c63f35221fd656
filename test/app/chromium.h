#pragma once

// The results page in a real headless browser (Debian's chromium, which
// scripts/setup installs), for the page's tests: the DOM after its
// scripts ran, the browser's log (console messages included), and
// measurements a test adds to a copy of the page.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace povbench::testing {

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// The flags of every run: a profile of the test's own in `dir`, and the
// window of a 1400 px wide screen.
inline std::string ChromiumCommand(const std::string& dir) {
  return "chromium --headless --no-sandbox --disable-gpu --no-first-run "
         "--disable-extensions --user-data-dir=" +
         dir +
         "/profile --enable-logging=stderr --v=0 --window-size=1400,1100 ";
}

// The DOM of `url` (a file:// address, maybe with #fragment) after its
// scripts ran; the browser's log in *log.
inline std::string DumpDom(const std::string& url, const std::string& dir,
                           std::string* log) {
  std::system((ChromiumCommand(dir) + "--dump-dom '" + url + "' >" + dir +
               "/dom.html 2>" + dir + "/dom.log")
                  .c_str());
  *log = ReadText(dir + "/dom.log");
  return ReadText(dir + "/dom.html");
}

inline void Screenshot(const std::string& url, const std::string& png,
                       const std::string& dir, std::string* log) {
  std::system((ChromiumCommand(dir) + "--screenshot=" + png + " '" + url +
               "' >/dev/null 2>" + dir + "/shot.log")
                  .c_str());
  *log = ReadText(dir + "/shot.log");
}

// What a copy of `page` measures once the page's scripts ran, in the
// body's data-check attribute (a JSON object, quotes as &quot;):
// `overflow`, the page's width beyond the window (a table or figure that
// does not fit makes the page scroll sideways); `outside`, boxes (table
// boxes, figures, panels, the map) whose right edge is beyond the window;
// `clipped`, figures whose drawing (text included) reaches outside their
// viewBox, where the browser cuts it.
inline constexpr const char kLayoutCheck[] = R"(<script>
(() => {
  const W = document.documentElement.clientWidth;  // Without a scroll bar.
  const boxes = ".tablebox, figure, .panels svg, .scroll, #map";
  const outside = [...document.querySelectorAll(boxes)]
      .filter(e => e.getBoundingClientRect().right > W + 0.5).length;
  const clipped = [...document.querySelectorAll("svg")].filter(svg => {
    const v = svg.viewBox.baseVal, b = svg.getBBox();
    return v && v.width > 0 && (b.x < v.x - 0.5 || b.y < v.y - 0.5 ||
        b.x + b.width > v.x + v.width + 0.5 || b.y + b.height > v.y + v.height + 0.5);
  }).length;
  const overflow = document.documentElement.scrollWidth - W;
  document.body.dataset.check = JSON.stringify({overflow, outside, clipped, window: window.innerWidth});
})();
</script>)";

// `page` with the layout check added at the end of its body, as
// `dir`/checked.html.
inline std::string WithLayoutCheck(const std::string& page,
                                   const std::string& dir) {
  std::string html = ReadText(page);
  html.insert(html.rfind("</body>"), kLayoutCheck);
  const std::string checked = dir + "/checked.html";
  WriteText(checked, html);
  return checked;
}

// The layout check's numbers in `dom` (null when it did not run).
inline nlohmann::json LayoutCheck(const std::string& dom) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("data-check=\"([^\"]*)\""))) {
    return nullptr;
  }
  std::string json = m[1];
  for (size_t at; (at = json.find("&quot;")) != std::string::npos;) {
    json.replace(at, 6, "\"");
  }
  return nlohmann::json::parse(json);
}

// At 1400 px the page scrolls down only: every table and figure within
// the window, no figure's text cut.
inline void ExpectFitsTheWindow(const std::string& dom) {
  const nlohmann::json check = LayoutCheck(dom);
  ASSERT_TRUE(check.is_object());
  EXPECT_EQ(check["window"], 1400);  // What the test asked for.
  EXPECT_LE(check["overflow"].get<double>(), 0.0) << check;
  EXPECT_EQ(check["outside"], 0) << check;
  EXPECT_EQ(check["clipped"], 0) << check;
}

}  // namespace povbench::testing
