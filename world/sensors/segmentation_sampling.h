#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "common/random.h"

// The sampling pieces of the segmentation model (segmentation.cc only),
// inline since they run once per run of pixels.
namespace povbench::segmentation_sampling {

// Geometric gaps: the number of failures before each success in
// Bernoulli(p) trials is floor(log U / log(1 - p)) with U uniform in
// (0, 1], one draw for a whole run of unchanged pixels. GapScale(p) is the
// 1 / log(1 - p) that Gap() multiplies by, computed once per model; it is
// 0 for p = 1, so that every gap is 0.
inline double GapScale(double p) {
  return p >= 1.0 ? 0.0 : 1.0 / std::log1p(-p);
}

inline int64_t Gap(double scale, Rng* rng) {
  const double gap = std::floor(std::log(1.0 - rng->Uniform()) * scale);
  // A gap beyond any image saturates instead of overflowing the cast.
  return gap < 1e18 ? static_cast<int64_t>(gap) : int64_t{1} << 60;
}

// The end of the run of bytes equal to p[i] in p[i, n), eight bytes at a
// time: label images are mostly long runs.
inline size_t RunEnd(const uint8_t* p, size_t i, size_t n) {
  const uint64_t pattern = 0x0101010101010101ULL * p[i];
  size_t j = i + 1;
  for (; j + 8 <= n; j += 8) {
    uint64_t word;
    std::memcpy(&word, p + j, sizeof(word));
    const uint64_t diff = word ^ pattern;
    if (diff != 0) {
      if constexpr (std::endian::native == std::endian::little) {
        return j + std::countr_zero(diff) / 8;
      } else {
        return j + std::countl_zero(diff) / 8;
      }
    }
  }
  while (j < n && p[j] == p[i]) {
    ++j;
  }
  return j;
}

// Poisson(lambda) by Knuth's product of uniforms, in pieces of at most 16
// (a sum of independent Poisson variables is Poisson) so that exp(-piece)
// stays far from underflow. O(lambda) draws, less than the blobs then cost
// to paint.
inline int Poisson(double lambda, Rng* rng) {
  int count = 0;
  while (lambda > 0.0) {
    const double piece = std::min(lambda, 16.0);
    lambda -= piece;
    const double limit = std::exp(-piece);
    double product = rng->Uniform();
    while (product > limit) {
      ++count;
      product *= rng->Uniform();
    }
  }
  return count;
}

}  // namespace povbench::segmentation_sampling
