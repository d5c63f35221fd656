#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "report/episode_result.h"

namespace povbench {

// A trajectory in a report, compact (docs/formats.md, `trajectory_d2`):
// every field of every sample rounded to thousandths of its unit (ms, mm,
// mm, mrad, mm/s, mrad/s), and of each field's sequence of integers u_k
// the second difference u_k - 2 u_(k-1) + u_(k-2), with u = 0 before the
// first sample; flat, six integers a sample. The robot moves smoothly, so
// most second differences are a digit or two: a sample takes about 15
// bytes where [t, x, y, yaw, v, omega] at 0.1 mm took 42. Summing twice
// gives the integers back exactly, so decoding never drifts.
inline constexpr double kTrajectoryUnitsPerUnit = 1000.0;
inline constexpr int kTrajectoryFields = 6;

nlohmann::json TrajectoryD2Json(const std::vector<TrajectorySample>& samples);
// The form every run writes, `trajectory`: [[t, x, y, yaw, v, omega], ...]
// in SI units, rounded to 1 ms, 0.1 mm, 1e-5 rad, 0.1 mm/s and 0.1 mrad/s.
nlohmann::json TrajectorySamplesJson(
    const std::vector<TrajectorySample>& samples);
// Throws std::invalid_argument unless `d2` is an array of integers, six a
// sample.
std::vector<TrajectorySample> TrajectoryFromD2(const nlohmann::json& d2);
// Reads `trajectory` back.
std::vector<TrajectorySample> TrajectoryFromSamples(
    const nlohmann::json& samples);

}  // namespace povbench
