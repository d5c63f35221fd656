// Report formats for Python, from the C++ that writes them, so that Python
// never keeps a second copy: the compact trajectory codec
// (report/trajectory_json.h, `trajectory_d2`), a report's scenario
// geometry read with its defaults (common/scenario_geometry.h) and the
// pictures' palette (common/palette.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/palette.h"
#include "common/scenario_geometry.h"
#include "python/bind_all.h"
#include "report/trajectory_json.h"
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace povbench {

namespace py = pybind11;

namespace {

using Sample = std::array<double, kTrajectoryFields>;

std::vector<Sample> FromD2(const std::vector<int64_t>& d2) {
  std::vector<Sample> out;
  for (const TrajectorySample& s : TrajectoryFromD2(nlohmann::json(d2))) {
    out.push_back({s.t, s.x, s.y, s.yaw, s.v, s.omega});
  }
  return out;
}

std::vector<int64_t> ToD2(const std::vector<Sample>& samples) {
  std::vector<TrajectorySample> trajectory;
  for (const Sample& s : samples) {
    trajectory.push_back({s[0], s[1], s[2], s[3], s[4], s[5]});
  }
  return TrajectoryD2Json(trajectory).get<std::vector<int64_t>>();
}

// Through Python's json, as the module's other JSON crossings do.
py::object Geometry(const py::handle& scenario) {
  const py::module_ json = py::module_::import("json");
  const nlohmann::json read =
      nlohmann::json::parse(json.attr("dumps")(scenario).cast<std::string>());
  return json.attr("loads")(
      ScenarioGeometryJson(ScenarioGeometryFromJson(read)).dump());
}

py::dict Palette() {
  py::list tracks;
  for (const Rgb& c : kTrackPalette) {
    tracks.append(HexColour(c));
  }
  py::dict out;
  out["tracks"] = tracks;
  out["start"] = HexColour(kStartColour);
  out["goal"] = HexColour(kGoalColour);
  out["moving_path"] = HexColour(kMovingPathColour);
  out["failed_track"] = HexColour(kFailedTrackColour);
  return out;
}

}  // namespace

void BindReport(py::module_& m) {
  // std::invalid_argument (a d2 of the wrong length) is Python's ValueError.
  m.def("trajectory_from_d2", &FromD2, py::arg("d2"),
        "A `trajectory_d2` (docs/formats.md) as [[t, x, y, yaw, v, omega], "
        "...] in s, m, m, rad, m/s, rad/s: the reports' own decoder.");
  m.def("trajectory_to_d2", &ToD2, py::arg("samples"),
        "[[t, x, y, yaw, v, omega], ...] as a `trajectory_d2`, as "
        "`povbench merge --compact-trajectories` writes it.");
  m.def("scenario_geometry", &Geometry, py::arg("scenario"),
        "A scenario of a report's context.scenarios as the C++ reads it "
        "(common/scenario_geometry.h): every key present, defaults for the "
        "missing, and each obstacle's `draw` (discs [x, y, r] and polygons "
        "that draw it whatever its kind), old reports' too.");
  m.def("palette", &Palette,
        "The colours of povbench's pictures (common/palette.h): tracks (the "
        "i-th planner's, modulo their number), start, goal, moving_path, "
        "failed_track, as \"#rrggbb\".");
}

}  // namespace povbench
