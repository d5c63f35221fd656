#include "report/trajectory_json.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace povbench {

namespace {

using Fields = std::array<double, kTrajectoryFields>;
using Integers = std::array<int64_t, kTrajectoryFields>;

Fields FieldsOf(const TrajectorySample& s) {
  return {s.t, s.x, s.y, s.yaw, s.v, s.omega};
}

TrajectorySample SampleOf(const Fields& f) {
  return {f[0], f[1], f[2], f[3], f[4], f[5]};
}

}  // namespace

nlohmann::json TrajectoryD2Json(const std::vector<TrajectorySample>& samples) {
  nlohmann::json out = nlohmann::json::array();
  Integers previous{};        // u_(k-1), 0 before the first sample.
  Integers previous_delta{};  // u_(k-1) - u_(k-2).
  for (const TrajectorySample& s : samples) {
    const Fields fields = FieldsOf(s);
    for (int i = 0; i < kTrajectoryFields; ++i) {
      const int64_t units = std::llround(fields[i] * kTrajectoryUnitsPerUnit);
      const int64_t delta = units - previous[i];
      out.push_back(delta - previous_delta[i]);
      previous_delta[i] = delta;
      previous[i] = units;
    }
  }
  return out;
}

std::vector<TrajectorySample> TrajectoryFromD2(const nlohmann::json& d2) {
  if (!d2.is_array() || d2.size() % kTrajectoryFields != 0) {
    throw std::invalid_argument(
        "\"trajectory_d2\" must be an array of six integers a sample");
  }
  std::vector<TrajectorySample> out;
  out.reserve(d2.size() / kTrajectoryFields);
  Integers units{};
  Integers delta{};
  for (size_t k = 0; k < d2.size(); k += kTrajectoryFields) {
    Fields fields;
    for (int i = 0; i < kTrajectoryFields; ++i) {
      const nlohmann::json& second = d2[k + i];
      if (!second.is_number_integer()) {
        throw std::invalid_argument(
            "\"trajectory_d2\" must hold integers only");
      }
      delta[i] += second.get<int64_t>();
      units[i] += delta[i];
      // Dividing (not multiplying by 1e-3) gives the double nearest the
      // decimal, so a sample reads back as the number it prints as.
      fields[i] = static_cast<double>(units[i]) / kTrajectoryUnitsPerUnit;
    }
    out.push_back(SampleOf(fields));
  }
  return out;
}

nlohmann::json TrajectorySamplesJson(
    const std::vector<TrajectorySample>& samples) {
  // Dividing by the scale (not multiplying by its inverse) gives the
  // double nearest the decimal, which prints short.
  const auto round = [](double x, double scale) {
    return std::round(x * scale) / scale;
  };
  nlohmann::json t = nlohmann::json::array();
  for (const TrajectorySample& s : samples) {
    t.push_back({round(s.t, 1e3), round(s.x, 1e4), round(s.y, 1e4),
                 round(s.yaw, 1e5), round(s.v, 1e4), round(s.omega, 1e4)});
  }
  return t;
}

std::vector<TrajectorySample> TrajectoryFromSamples(
    const nlohmann::json& samples) {
  std::vector<TrajectorySample> out;
  out.reserve(samples.size());
  for (const auto& s : samples) {
    if (!s.is_array() || s.size() < kTrajectoryFields) {
      throw std::invalid_argument(
          "a trajectory sample is [t, x, y, yaw, v, omega]");
    }
    Fields fields;
    for (int i = 0; i < kTrajectoryFields; ++i) {
      if (!s[i].is_number()) {
        throw std::invalid_argument("a trajectory sample holds numbers only");
      }
      fields[i] = s[i].get<double>();
    }
    out.push_back(SampleOf(fields));
  }
  return out;
}

}  // namespace povbench
