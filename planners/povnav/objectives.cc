#include "planners/povnav/objectives.h"

#include <cmath>
#include <numbers>

namespace povbench::povnav {

double Deviation(const Eigen::Vector2d& p, double goal_angle) {
  double d = std::remainder(PlanningAngle(p) - goal_angle,
                            2.0 * std::numbers::pi);  // In [-pi, pi].
  return std::abs(d);
}

double Distance(const Eigen::Vector2d& p) {
  return p.norm();
}

std::vector<HorizonPixel> HorizonPixels(const std::vector<int>& psi,
                                        const PlanningFrame& frame,
                                        double goal_angle) {
  std::vector<HorizonPixel> out;
  out.reserve(psi.size());
  for (int u = 0; u < static_cast<int>(psi.size()); ++u) {
    if (psi[u] >= frame.height) {
      continue;
    }
    HorizonPixel h;
    h.u = u;
    h.v = psi[u];
    h.p = frame.FromPixel(u, psi[u]);
    h.f1 = Deviation(h.p, goal_angle);
    h.f2 = Distance(h.p);
    out.push_back(h);
  }
  return out;
}

}  // namespace povbench::povnav
