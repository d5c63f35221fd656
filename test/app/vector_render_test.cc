// `povbench render map|tick --out X.svg|X.pdf`: vector figures that a real
// browser draws (Debian's chromium, as the results page's test uses it;
// the PDF through Mozilla's PDF.js from Debian's libjs-pdf, since headless
// Chromium has no PDF viewer), and --out's extension checked before any
// replay.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test/test_support.h"

namespace povbench {
namespace {

using ::testing::HasSubstr;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Headless Chromium on `url`: a screenshot of `size` into `png`, and the
// DOM after the scripts ran (with --virtual-time-budget, PDF.js's promises
// settle before the dump).
std::string Chromium(const std::string& url, cv::Size size,
                     const std::string& png) {
  const std::string dir = std::filesystem::path(png).parent_path().string();
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-extensions --hide-scrollbars --virtual-time-budget=20000 "
      "--allow-file-access-from-files "
      "--user-data-dir=" +
      dir + "/profile ";
  std::system(("chromium" + flags + "--window-size=" +
               std::to_string(size.width) + "," + std::to_string(size.height) +
               " --screenshot=" + png + " " + url + " >/dev/null 2>&1")
                  .c_str());
  std::system(("chromium" + flags + "--dump-dom " + url + " >" + dir +
               "/dom.html 2>/dev/null")
                  .c_str());
  return ReadText(dir + "/dom.html");
}

// Not blank: most pixels not the page's white (the arena's light ground,
// the panel's dark images), and more than a few colours' worth of
// variation.
void ExpectNotBlank(const cv::Mat& shot) {
  ASSERT_FALSE(shot.empty());
  cv::Mat grey;
  cv::cvtColor(shot, grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 20.0);
  EXPECT_GT(cv::countNonZero(grey < 245), grey.total() / 2);
}

// A page that draws page 1 of `pdf` with PDF.js at one CSS px per PDF
// point and writes its size and text into the DOM.
std::string PdfPage(const std::string& pdf) {
  const std::string js = POVBENCH_PDFJS_DIR;
  return "<!DOCTYPE html><html><body style=\"margin:0\">"
         "<canvas id=\"page\"></canvas><pre id=\"text\"></pre>"
         "<script src=\"file://" +
         js + "/pdf.js\"></script><script src=\"file://" + js +
         "/pdf.worker.js\"></script><script>"
         "pdfjsLib.getDocument({url: 'file://" +
         pdf +
         "'}).promise.then(async doc => {"
         "  const page = await doc.getPage(1);"
         "  const viewport = page.getViewport({scale: 1});"
         "  const canvas = document.getElementById('page');"
         "  canvas.width = viewport.width; canvas.height = viewport.height;"
         "  await page.render({canvasContext: canvas.getContext('2d'),"
         "                     viewport}).promise;"
         "  const text = await page.getTextContent();"
         "  document.getElementById('text').textContent ="
         "      text.items.map(i => i.str).join('|');"
         "  document.body.dataset.pages = doc.numPages;"
         "  document.body.dataset.size = viewport.width + 'x' + "
         "viewport.height;"
         "}).catch(e => { document.body.dataset.error = String(e); });"
         "</script></body></html>";
}

class VectorRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(testing::TempDir("vector_render"));
    const auto run = testing::RunPovbench(
        "run " + testing::SourcePath("test/report/data/tiny_suite.json") +
        " --pairs 1 --planners povnav,dwa-full --quiet --out " + *dir_ +
        "/r.json");
    ASSERT_EQ(run.status, 0) << run.err;
  }
  static std::string Render(const std::string& what, const std::string& out) {
    const auto r = testing::RunPovbench("render " + what + " " + *dir_ +
                                        "/r.json --out " + *dir_ + "/" + out);
    EXPECT_EQ(r.status, 0) << r.err;
    return *dir_ + "/" + out;
  }
  static std::string* dir_;
};

std::string* VectorRender::dir_ = nullptr;

TEST_F(VectorRender, TheSvgMapDrawsInChromiumAsThePngDoes) {
  const std::string svg = Render("map --episode env1:0", "map.svg");
  const std::string png = Render("map --episode env1:0", "map.png");
  const cv::Mat raster = cv::imread(png);
  ASSERT_FALSE(raster.empty());
  const std::string text = ReadText(svg);
  EXPECT_THAT(
      text, HasSubstr("width=\"" + std::to_string(raster.cols) +
                      "px\" height=\"" + std::to_string(raster.rows) + "px\""));
  Chromium("file://" + svg, raster.size(), *dir_ + "/svg.png");
  const cv::Mat shot = cv::imread(*dir_ + "/svg.png");
  ASSERT_EQ(shot.size(), raster.size());
  ExpectNotBlank(shot);
  // The same picture: the browser's rendering of the vector file and
  // OpenCV's raster differ at edges and in the fonts, not in what is where.
  cv::Mat a, b, diff;
  cv::GaussianBlur(shot, a, {9, 9}, 0);
  cv::GaussianBlur(raster, b, {9, 9}, 0);
  cv::absdiff(a, b, diff);
  EXPECT_LT(cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2], 3 * 8.0);
}

TEST_F(VectorRender, ThePdfTickDrawsInPdfJsWithItsTextAndPageSize) {
  const std::string pdf =
      Render("tick --episode env1:0:povnav --tick 5", "tick.pdf");
  const std::string bytes = ReadText(pdf);
  ASSERT_EQ(bytes.rfind("%PDF-", 0), 0u);
  std::smatch box;
  ASSERT_TRUE(std::regex_search(
      bytes, box, std::regex("/MediaBox \\[ 0 0 (\\d+) (\\d+) \\]")));
  const cv::Size size(std::stoi(box[1]), std::stoi(box[2]));
  const std::string page = *dir_ + "/pdf.html";
  std::ofstream(page) << PdfPage(pdf);
  const std::string dom = Chromium("file://" + page, size, *dir_ + "/pdf.png");
  EXPECT_THAT(dom, HasSubstr("data-pages=\"1\"")) << dom.substr(0, 2000);
  EXPECT_THAT(dom, HasSubstr("data-size=\"" + std::to_string(size.width) + "x" +
                             std::to_string(size.height) + "\""));
  // Text is text: the map's legend, the panel's title and legend.
  EXPECT_THAT(dom, HasSubstr("goal (success radius)"));
  EXPECT_THAT(dom, HasSubstr("povnav (success)"));
  EXPECT_THAT(dom, HasSubstr("t = 0.5 s"));
  EXPECT_THAT(dom, HasSubstr("horizon"));
  ExpectNotBlank(cv::imread(*dir_ + "/pdf.png"));
}

TEST_F(VectorRender, AnUnknownExtensionIsOneLineListingTheKnownOnes) {
  const auto r = testing::RunPovbench("render map " + *dir_ +
                                      "/r.json --episode env1:0 --out " +
                                      *dir_ + "/map.gif");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--out"));
  EXPECT_THAT(r.err, HasSubstr("\".gif\""));
  EXPECT_THAT(r.err, HasSubstr(".png, .jpg, .svg or .pdf"));
  EXPECT_FALSE(std::filesystem::exists(*dir_ + "/map.gif"));
}

TEST_F(VectorRender, CropShrinksTheMapAndVideoRefusesScaleAndCrop) {
  const cv::Mat full = cv::imread(Render("map --episode env1:0", "full.png"));
  const cv::Mat crop =
      cv::imread(Render("map --episode env1:0 --crop", "crop.png"));
  ASSERT_FALSE(full.empty());
  ASSERT_FALSE(crop.empty());
  // env1 is 30 m square; its pairs are 5 to 9 m apart (the tiny suite).
  EXPECT_LT(crop.cols * crop.rows, full.cols * full.rows / 2);
  for (const std::string option : {"--scale 10", "--crop"}) {
    const auto r = testing::RunPovbench("render video " + *dir_ +
                                        "/r.json --episode env1:0 " + option +
                                        " --out " + *dir_ + "/v.mp4");
    EXPECT_EQ(r.status, 2) << option;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("not for video")) << option;
  }
  EXPECT_FALSE(std::filesystem::exists(*dir_ + "/v.mp4"));
}

}  // namespace
}  // namespace povbench
