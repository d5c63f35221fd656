#include "planners/vision/horizon.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace povbench {

void VisualHorizon(const cv::Mat& mask, std::vector<int>* psi) {
  if (mask.type() != CV_8U || mask.empty()) {
    throw std::invalid_argument("VisualHorizon needs a non-empty CV_8U mask");
  }
  const int w = mask.cols;
  const int h = mask.rows;
  psi->assign(w, h);
  // Sweep rows upwards, row-major for the cache: a column stays alive while
  // every pixel below is navigable. The per-row pass is branch-free byte
  // arithmetic the compiler vectorises; only rows where a column dies pay
  // for finding it (psi = that row + 1).
  std::vector<uint8_t> alive(w, 1);
  std::vector<uint8_t> next(w);
  int remaining = w;
  for (int v = h - 1; v >= 0 && remaining > 0; --v) {
    // Byte pointers may alias anything; __restrict lets them vectorise.
    const uint8_t* __restrict row = mask.ptr<uint8_t>(v);
    const uint8_t* __restrict was = alive.data();
    uint8_t* __restrict now = next.data();
    uint8_t died = 0;
    for (int u = 0; u < w; ++u) {
      const uint8_t keep = was[u] & static_cast<uint8_t>(row[u] >> 7);
      died |= was[u] ^ keep;
      now[u] = keep;
    }
    if (died != 0) {
      // Most rows lose a few columns: compare eight at a time and look
      // closer only where a word changed (a fixed-size copy, which the
      // compiler makes one load; the last columns of a width not a
      // multiple of eight one by one).
      for (int u0 = 0; u0 < w; u0 += 8) {
        const int u1 = std::min(u0 + 8, w);
        if (u1 - u0 == 8) {
          uint64_t a;
          uint64_t b;
          std::memcpy(&a, alive.data() + u0, 8);
          std::memcpy(&b, next.data() + u0, 8);
          if (a == b) {
            continue;
          }
        }
        for (int u = u0; u < u1; ++u) {
          if (alive[u] != next[u]) {
            (*psi)[u] = v + 1;
            --remaining;
          }
        }
      }
    }
    alive.swap(next);
  }
  // Columns still alive are navigable to the top row.
  for (int u = 0; u < w; ++u) {
    if (alive[u]) {
      (*psi)[u] = 0;
    }
  }
}

std::vector<int> VisualHorizon(const cv::Mat& mask) {
  std::vector<int> psi;
  VisualHorizon(mask, &psi);
  return psi;
}

cv::Mat NavigabilityImage(const std::vector<int>& psi, int height) {
  const int w = static_cast<int>(psi.size());
  cv::Mat image(height, w, CV_8U, cv::Scalar(0));
  for (int v = 0; v < height; ++v) {
    uint8_t* row = image.ptr<uint8_t>(v);
    for (int u = 0; u < w; ++u) {
      row[u] = v >= psi[u] ? 255 : 0;
    }
  }
  return image;
}

}  // namespace povbench
