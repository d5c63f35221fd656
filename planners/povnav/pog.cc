#include "planners/povnav/pog.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace povbench::povnav {

Pog PeripheralOpticGoal(double theta, const PlanningFrame& frame) {
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  theta = std::clamp(theta, -std::numbers::pi, std::numbers::pi);
  // Border distances from p^s in the planning frame.
  const double top = frame.v_s;                    // p_x at v = 0.
  const double left = frame.u_s;                   // p_y at u = 0.
  const double right = frame.width - frame.u_s;    // -p_y at u = W.
  const double bottom = frame.v_s - frame.height;  // p_x at v = H (0).
  Pog pog;
  if (std::abs(theta) <= kHalfPi) {
    const double c = std::cos(theta);  // >= 0 here.
    const double s = std::sin(theta);
    // The ray p = t (c, s) leaves the image at the nearest border. Each
    // border is tried only when the ray heads towards it (positive
    // denominator); cos and sin never vanish together, so t is finite.
    double t = std::numeric_limits<double>::infinity();
    if (c > 0.0) {
      t = top / c;
    }
    if (s > 0.0) {
      t = std::min(t, left / s);
    } else if (s < 0.0) {
      t = std::min(t, right / -s);
    }
    pog.point = {c * t, s * t};
    pog.angle = theta;
    pog.behind = false;
    return pog;
  }
  // Bottom border: fraction 1 at the corner (|theta| = pi/2), 0 below p^s.
  const double fraction = (std::numbers::pi - std::abs(theta)) / kHalfPi;
  const double side = theta > 0.0 ? left : -right;
  pog.point = {bottom, side * fraction};
  pog.angle = theta > 0.0 ? kHalfPi : -kHalfPi;
  pog.behind = true;
  return pog;
}

}  // namespace povbench::povnav
