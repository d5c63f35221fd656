// povbench.Env and povbench.VectorEnv, the C++ halves: stepping, batched
// observations and renders. Rewards, spaces and the Gymnasium-style API are
// in povbench/env.py.
#include <cstring>

#include "python/bind_all.h"
#include "python/env_core.h"
#include "python/vector_env.h"
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace povbench {

namespace py = pybind11;

namespace {

PlannerNeeds SensorsFrom(const std::vector<std::string>& names) {
  PlannerNeeds needs;
  for (const std::string& n : names) {
    if (n == "mask") {
      needs.mask = true;
    } else if (n == "labels") {
      needs.labels = true;
    } else if (n == "depth") {
      needs.depth = true;
    } else {
      throw py::value_error("unknown sensor \"" + n +
                            "\" (known: mask, labels, depth)");
    }
  }
  return needs;
}

// Copies a CV_8U or CV_32F image into rows of `out` (contiguous H x W).
void CopyImage(const cv::Mat& image, void* out) {
  const size_t row = image.cols * image.elemSize();
  auto* dst = static_cast<uint8_t*>(out);
  for (int r = 0; r < image.rows; ++r) {
    std::memcpy(dst + r * row, image.ptr(r), row);
  }
}

py::array Rgb(const cv::Mat& rgb) {
  py::array_t<uint8_t> out({rgb.rows, rgb.cols, 3});
  CopyImage(rgb, out.mutable_data());
  return out;
}

// The observation's arrays, one environment or a batch of `n`: images
// (n, H, W), goal and velocity (n, 2) and time (n) float64 (the
// planner's own numbers, so that driving through Env changes nothing).
struct ObservationBuffers {
  ObservationBuffers(const PlannerNeeds& sensors, const CameraModel& camera,
                     py::ssize_t n, bool batched) {
    auto shape = [&](std::vector<py::ssize_t> tail) {
      if (batched) {
        tail.insert(tail.begin(), n);
      }
      return tail;
    };
    const py::ssize_t h = camera.height(), w = camera.width();
    if (sensors.mask) {
      mask = py::array_t<uint8_t>(shape({h, w}));
    }
    if (sensors.labels) {
      labels = py::array_t<uint8_t>(shape({h, w}));
    }
    if (sensors.depth) {
      depth = py::array_t<float>(shape({h, w}));
    }
    goal = py::array_t<double>(shape({2}));
    velocity = py::array_t<double>(shape({2}));
    time = py::array_t<double>(shape({}));
    image_pixels = static_cast<size_t>(h * w);
  }

  // Environment i's observation into slot i (no GIL needed).
  void Fill(size_t i, const Observation& o) {
    if (mask.size() > 0) {
      CopyImage(o.mask, mask.mutable_data() + i * image_pixels);
    }
    if (labels.size() > 0) {
      CopyImage(o.labels, labels.mutable_data() + i * image_pixels);
    }
    if (depth.size() > 0) {
      CopyImage(o.depth, depth.mutable_data() + i * image_pixels);
    }
    double* g = goal.mutable_data() + 2 * i;
    g[0] = o.goal_body.x();
    g[1] = o.goal_body.y();
    double* v = velocity.mutable_data() + 2 * i;
    v[0] = o.v;
    v[1] = o.omega;
    time.mutable_data()[i] = o.time;
  }

  py::dict Dict() const {
    py::dict d;
    if (mask.size() > 0)
      d["mask"] = mask;
    if (labels.size() > 0)
      d["labels"] = labels;
    if (depth.size() > 0)
      d["depth"] = depth;
    d["goal"] = goal;
    d["velocity"] = velocity;
    d["time"] = time;
    return d;
  }

  py::array_t<uint8_t> mask{py::ssize_t{0}}, labels{py::ssize_t{0}};
  py::array_t<float> depth{py::ssize_t{0}};
  py::array_t<double> goal, velocity, time;
  size_t image_pixels = 0;
};

py::object ResultDict(const EpisodeResult& r) {
  return py::module_::import("json").attr("loads")(ToJson(r).dump());
}

// An environment with the sensors it was made with (EnvCore forgets the
// names, Python wants them back).
struct PyEnv {
  PyEnv(const LoadedSuite& suite, const std::string& scenario,
        const std::vector<std::string>& sensors)
      : needs(SensorsFrom(sensors)), core(suite, scenario, needs) {}
  PlannerNeeds needs;
  EnvCore core;
};

py::dict EnvObservation(const PyEnv& env) {
  const EpisodeStepper& e = env.core.episode();
  ObservationBuffers out(env.needs, *e.observation().camera, 1, false);
  out.Fill(0, e.observation());
  return out.Dict();
}

void BindEnvCore(py::module_& m) {
  py::class_<PyEnv>(m, "_Env")
      .def(py::init<const LoadedSuite&, const std::string&,
                    const std::vector<std::string>&>(),
           py::arg("suite"), py::arg("scenario"), py::arg("sensors"))
      .def_property_readonly("pair_count",
                             [](const PyEnv& e) { return e.core.pair_count(); })
      .def_property_readonly(
          "scenario_name",
          [](const PyEnv& e) { return e.core.prepared().scenario.name; })
      .def_property_readonly(
          "camera",
          [](const PyEnv& e) {
            return CameraModel(e.core.prepared().scenario.camera);
          })
      .def_property_readonly(
          "robot",
          [](const PyEnv& e) { return e.core.prepared().scenario.robot; })
      .def_property_readonly(
          "goal_tolerance",
          [](const PyEnv& e) {
            return e.core.prepared().scenario.episodes.goal_tolerance;
          })
      .def(
          "reset",
          [](PyEnv& e, int pair, std::optional<uint64_t> seed) {
            py::gil_scoped_release release;
            e.core.Reset(pair, seed);
          },
          py::arg("pair"), py::arg("seed"))
      .def(
          "step",
          [](PyEnv& e, double v, double omega) {
            py::gil_scoped_release release;
            e.core.Step({v, omega});
          },
          py::arg("v"), py::arg("omega"))
      .def("observation", &EnvObservation)
      .def_property_readonly(
          "done", [](const PyEnv& e) { return e.core.episode().done(); })
      .def_property_readonly(
          "goal_distance",
          [](const PyEnv& e) { return e.core.episode().goal_distance(); })
      .def_property_readonly(
          "pair",
          [](const PyEnv& e) { return e.core.episode().setup().pair.index; })
      .def("result", [](const PyEnv& e) { return ResultDict(e.core.Result()); })
      .def("render_map", [](const PyEnv& e) { return Rgb(e.core.RenderMap()); })
      .def("render_planning",
           [](const PyEnv& e) { return Rgb(e.core.RenderPlanning()); });
}

// A VectorEnvCore with its output buffers, refilled by every step.
struct PyVectorEnv {
  PyVectorEnv(const LoadedSuite& suite,
              const std::vector<std::string>& scenarios, int n,
              const std::vector<std::string>& sensors, uint64_t seed, int jobs)
      : needs(SensorsFrom(sensors)),
        core(suite, scenarios, n, needs, seed, jobs) {}
  PlannerNeeds needs;
  VectorEnvCore core;
};

ObservationBuffers VectorBuffers(const PyVectorEnv& v) {
  const CameraModel camera(v.core.slot(0).env->prepared().scenario.camera);
  return ObservationBuffers(v.needs, camera, v.core.size(), true);
}

void CheckSameCamera(const PyVectorEnv& v) {
  const CameraSpec& a = v.core.slot(0).env->prepared().scenario.camera;
  for (int i = 1; i < v.core.size(); ++i) {
    const CameraSpec& b = v.core.slot(i).env->prepared().scenario.camera;
    if (a.width != b.width || a.height != b.height) {
      throw py::value_error(
          "VectorEnv: every scenario's camera must have the same image size");
    }
  }
}

py::dict VectorReset(PyVectorEnv& v, std::optional<uint64_t> seed) {
  ObservationBuffers out = VectorBuffers(v);
  {
    py::gil_scoped_release release;
    v.core.ResetAll(seed);
    for (int i = 0; i < v.core.size(); ++i) {
      out.Fill(i, v.core.slot(i).env->episode().observation());
    }
  }
  return out.Dict();
}

// One step of every environment: (obs, distance before, distance after,
// ended, results of the ended).
py::tuple VectorStep(
    PyVectorEnv& v,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  const py::ssize_t n = v.core.size();
  if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 2) {
    throw py::value_error("actions must have shape (" + std::to_string(n) +
                          ", 2)");
  }
  ObservationBuffers out = VectorBuffers(v);
  py::array_t<double> before(n), after(n);
  py::array_t<bool> ended(n);
  double* b = before.mutable_data();
  double* d = after.mutable_data();
  bool* e = ended.mutable_data();
  {
    py::gil_scoped_release release;
    v.core.Step(a.data(), [&](int i) {
      const VectorSlot& s = v.core.slot(i);
      b[i] = s.last_distance;
      d[i] =
          s.ended ? s.final.final_distance_m : s.env->episode().goal_distance();
      e[i] = s.ended;
      out.Fill(i, s.env->episode().observation());
    });
  }
  py::list finals;
  for (py::ssize_t i = 0; i < n; ++i) {
    finals.append(e[i] ? ResultDict(v.core.slot(i).final) : py::none());
  }
  return py::make_tuple(out.Dict(), before, after, ended, finals);
}

void BindVectorEnvCore(py::module_& m) {
  py::class_<PyVectorEnv>(m, "_VectorEnv")
      .def(py::init([](const LoadedSuite& suite,
                       const std::vector<std::string>& scenarios, int n,
                       const std::vector<std::string>& sensors, uint64_t seed,
                       int jobs) {
             if (n < 1) {
               throw py::value_error("n must be >= 1");
             }
             auto v = std::make_unique<PyVectorEnv>(suite, scenarios, n,
                                                    sensors, seed, jobs);
             CheckSameCamera(*v);
             return v;
           }),
           py::arg("suite"), py::arg("scenarios"), py::arg("n"),
           py::arg("sensors"), py::arg("seed"), py::arg("jobs"))
      .def_property_readonly("size",
                             [](const PyVectorEnv& v) { return v.core.size(); })
      .def_property_readonly(
          "pairs",
          [](const PyVectorEnv& v) {
            std::vector<int> pairs;
            for (int i = 0; i < v.core.size(); ++i) {
              pairs.push_back(v.core.slot(i).env->episode().setup().pair.index);
            }
            return pairs;
          })
      .def("reset", &VectorReset, py::arg("seed"))
      .def("step", &VectorStep, py::arg("actions"));
}

}  // namespace

void BindEnv(py::module_& m) {
  BindEnvCore(m);
  BindVectorEnvCore(m);
}

}  // namespace povbench
