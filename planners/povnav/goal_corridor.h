#pragma once

#include <vector>

namespace povbench::povnav {

// povbench's final approach (not in the paper): whether the straight image
// segment from the bottom row at column `start_u` to pixel (u, v), widened
// row by row by `half_width[row]` columns on each side, lies on navigable
// ground below the visual horizon psi (pixel (r, c) is navigable ground
// when psi[c] <= r). Columns beyond the image border are unseen and do not
// count against the corridor, as FreeSpace treats them. Below the horizon
// a column shows ground up to its first obstacle, so a corridor that passes
// is visible, obstacle-free ground the robot's body fits through.
bool CorridorOnNavigableGround(const std::vector<int>& psi, int height,
                               const std::vector<int>& half_width,
                               double start_u, int u, int v);

}  // namespace povbench::povnav
