#include "engine/machine_speed.h"

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <vector>

namespace povbench {

namespace {

double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// Four passes of a 3 x 3 box blur over a 640 x 480 image and a sum of the
// result: about 1.5 ms on a 2020s core, cache-bound like a camera frame.
constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr int kPixels = kWidth * kHeight;

float Workload(float* a, float* b) {
  for (int pass = 0; pass < 4; ++pass) {
    const float* in = a;
    float* out = b;
    for (int y = 1; y + 1 < kHeight; ++y) {
      for (int x = 1; x + 1 < kWidth; ++x) {
        float s = 0.0f;
        for (int dy = -1; dy <= 1; ++dy) {
          const float* row = &in[(y + dy) * kWidth + x];
          s += row[-1] + row[0] + row[1];
        }
        out[y * kWidth + x] = s * (1.0f / 9.0f);
      }
    }
    std::swap(a, b);
  }
  float sum = 0.0f;
  for (int i = 0; i < kPixels; ++i) {
    sum += a[i];
  }
  return sum;
}

}  // namespace

double TimeFixedWorkloadMs(int runs) {
  // Both images in one buffer, the second offset by 1 KiB from the first's
  // 4 KiB alignment: two separate allocations land at addresses that
  // differ from process to process, and reading one image while writing
  // the other at the same offset modulo 4 KiB stalls the loads
  // (4K aliasing), which made the figure vary by 50 % between runs.
  std::vector<float> buffer(2 * kPixels + 4096, 0.0f);
  float* a =
      buffer.data() +
      (1024 - reinterpret_cast<uintptr_t>(buffer.data()) % 4096 / 4) % 1024;
  float* b = a + kPixels + 256;
  for (int i = 0; i < kPixels; ++i) {
    a[i] = static_cast<float>(i % 251);
  }
  double best = 1e300;
  volatile float sink = 0.0f;  // Keeps the work from being optimised away.
  for (int run = 0; run < runs; ++run) {
    const double start = ThreadCpuMs();
    sink = sink + Workload(a, b);
    best = std::min(best, ThreadCpuMs() - start);
  }
  return best;
}

}  // namespace povbench
