#include "planners/povnav/goal_corridor.h"

#include <algorithm>
#include <cmath>

namespace povbench::povnav {

bool CorridorOnNavigableGround(const std::vector<int>& psi, int height,
                               const std::vector<int>& half_width,
                               double start_u, int u, int v) {
  const int w = static_cast<int>(psi.size());
  if (u < 0 || u >= w || v < 0 || v >= height) {
    return false;
  }
  const int bottom = height - 1;
  const double target = u + 0.5;
  for (int row = bottom; row >= v; --row) {
    // Centre of the segment at this row, from the bottom pixel's centre.
    const double s = bottom == v ? 1.0 : double(bottom - row) / (bottom - v);
    const double centre = start_u + s * (target - start_u);
    const int c = static_cast<int>(std::floor(centre));
    const int lo = std::max(0, c - half_width[row]);
    const int hi = std::min(w - 1, c + half_width[row]);
    for (int col = lo; col <= hi; ++col) {
      if (psi[col] > row) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace povbench::povnav
