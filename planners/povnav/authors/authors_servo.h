#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "planners/api/observation.h"

namespace povbench::povnav::authors {

// A PD loop as the authors' code runs it: no integral term, and the
// derivative low-passed,
//   d_f <- lowpass d_f + (1 - lowpass) d_raw,  d_raw = (e - e_prev) / dt,
//   u = kp e + kd d_f.
// d_raw is 0 on the first tick (after construction or Reset()) and when
// dt <= 0; d_f starts at 0.
class PdLoop {
 public:
  PdLoop(double kp, double kd, double lowpass)
      : kp_(kp), kd_(kd), lowpass_(lowpass) {}

  double Step(double error, double dt);
  void Reset();
  double derivative() const { return derivative_; }

 private:
  double kp_;
  double kd_;
  double lowpass_;
  bool has_previous_ = false;
  double previous_ = 0.0;
  double derivative_ = 0.0;  // d_f
};

// The proximity feature lambda (px): the minimum over columns of the
// height of the navigable run standing on the bottom row (0 for a column
// whose bottom pixel is not navigable), i.e. min_u (H - psi(u)) with
// povbench's visual horizon psi. `psi` is scratch.
int BottomRunProximity(const cv::Mat& mask, std::vector<int>* psi);

// The unit phi enters the omega loop in (README.md, choice 7).
enum class PhiUnit { kRad, kDeg };

struct AuthorsServoGains {
  double kp_goal = 0.4;  // v_goal = PD on the goal distance (m)
  double kd_goal = 0.7;
  double kp_prox = 0.015;  // v_prox = PD on e = lambda - lambda0 (px)
  double kd_prox = 0.0011;
  double lambda0 = 50.0;    // px
  double prox_band = 20.0;  // px: v = v_prox while e < prox_band
  double kp_phi = 0.07;     // omega = PD on phi
  double kd_phi = 0.02;
  PhiUnit phi_unit = PhiUnit::kRad;
  double lowpass = 0.8;
  double v_max = 0.5;       // m/s: |v| <= v_max
  double omega_max = 3.14;  // rad/s: |omega| <= omega_max
};

// The three PD loops. Every loop steps on every tick, whichever speed loop
// is used, so that its derivative stays current; v = v_prox when
// e < prox_band (negative, reversing, when lambda < lambda0), else v_goal.
class AuthorsServo {
 public:
  explicit AuthorsServo(const AuthorsServoGains& gains);

  // `phi` (rad, positive left) is the guide node's angle; nullopt when
  // there is none: omega is 0 and its loop restarts.
  Action Step(double goal_distance, double lambda,
              const std::optional<double>& phi, double dt);
  void Reset();

 private:
  AuthorsServoGains gains_;
  PdLoop goal_;
  PdLoop prox_;
  PdLoop phi_;
};

}  // namespace povbench::povnav::authors
