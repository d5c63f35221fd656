#include "python/py_observation.h"

#include <stdexcept>

#include <pybind11/stl.h>

namespace povbench {

namespace py = pybind11;

const Observation& PyObservation::get() const {
  if (observation_ == nullptr) {
    throw std::runtime_error(
        "this observation has expired: its images are valid during act() "
        "only (copy what you keep: obs.mask.copy())");
  }
  return *observation_;
}

py::object ImageView(const cv::Mat& image, py::handle owner) {
  if (image.empty()) {
    return py::none();
  }
  const auto rows = static_cast<py::ssize_t>(image.rows);
  const auto cols = static_cast<py::ssize_t>(image.cols);
  const auto step = static_cast<py::ssize_t>(image.step[0]);
  py::array view;
  if (image.type() == CV_8U) {
    view = py::array_t<uint8_t>({rows, cols}, {step, py::ssize_t{1}},
                                image.ptr<uint8_t>(), owner);
  } else if (image.type() == CV_32F) {
    view = py::array_t<float>({rows, cols},
                              {step, static_cast<py::ssize_t>(sizeof(float))},
                              image.ptr<float>(), owner);
  } else {
    throw std::invalid_argument("an image of an unexpected OpenCV type");
  }
  // Read-only: the buffer is the harness's, shared with what follows.
  py::detail::array_proxy(view.ptr())->flags &=
      ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

namespace {

// The scan's ranges as a read-only float32 (beams,) view, or None.
py::object ScanView(const LaserScan* scan, py::handle owner) {
  if (scan == nullptr) {
    return py::none();
  }
  py::array view = py::array_t<float>(
      {static_cast<py::ssize_t>(scan->ranges.size())},
      {static_cast<py::ssize_t>(sizeof(float))}, scan->ranges.data(), owner);
  py::detail::array_proxy(view.ptr())->flags &=
      ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

TraceFrame FrameFromName(const std::string& name) {
  if (name == "image") {
    return TraceFrame::kImage;
  }
  if (name == "body") {
    return TraceFrame::kBody;
  }
  throw std::invalid_argument("frame must be \"image\" or \"body\", not \"" +
                              name + "\"");
}

TraceColor ColorFrom(const std::array<int, 3>& rgb) {
  return {static_cast<uint8_t>(rgb[0]), static_cast<uint8_t>(rgb[1]),
          static_cast<uint8_t>(rgb[2])};
}

void BindTrace(py::module_& m) {
  py::class_<PlannerTrace>(m, "Trace",
                           "What a planner records about one decision, for "
                           "renders (filled only when obs.trace is not None)")
      .def(
          "scalar",
          [](PlannerTrace& t, const std::string& name, double value) {
            t.scalars[name] = value;
          },
          py::arg("name"), py::arg("value"))
      .def(
          "note",
          [](PlannerTrace& t, const std::string& name,
             const std::string& text) { t.notes[name] = text; },
          py::arg("name"), py::arg("text"))
      .def(
          "point",
          [](PlannerTrace& t, const std::string& name,
             const std::array<double, 2>& xy, const std::string& frame,
             const std::array<int, 3>& color, int radius) {
            t.points.push_back({name,
                                FrameFromName(frame),
                                {xy[0], xy[1]},
                                ColorFrom(color),
                                radius});
          },
          py::arg("name"), py::arg("xy"), py::arg("frame") = "image",
          py::arg("color") = std::array<int, 3>{255, 255, 255},
          py::arg("radius") = 3)
      .def(
          "polyline",
          [](PlannerTrace& t, const std::string& name,
             const std::vector<std::array<double, 2>>& points,
             const std::string& frame, const std::array<int, 3>& color,
             int thickness) {
            TracePolyline line{
                name, FrameFromName(frame), {}, ColorFrom(color), thickness};
            for (const auto& p : points) {
              line.points.emplace_back(p[0], p[1]);
            }
            t.lines.push_back(std::move(line));
          },
          py::arg("name"), py::arg("points"), py::arg("frame") = "image",
          py::arg("color") = std::array<int, 3>{255, 255, 255},
          py::arg("thickness") = 1)
      .def_property_readonly("scalars",
                             [](const PlannerTrace& t) { return t.scalars; })
      .def_property_readonly("notes",
                             [](const PlannerTrace& t) { return t.notes; });
}

void BindCamera(py::module_& m) {
  py::class_<CameraModel>(m, "CameraModel",
                          "The calibrated pinhole camera on the robot")
      .def_property_readonly("width", &CameraModel::width)
      .def_property_readonly("height", &CameraModel::height)
      .def_property_readonly("fx", &CameraModel::fx)
      .def_property_readonly("fy", &CameraModel::fy)
      .def_property_readonly("cx", &CameraModel::cx)
      .def_property_readonly("cy", &CameraModel::cy)
      .def_property_readonly("pitch", &CameraModel::pitch)
      .def_property_readonly("mount_height", &CameraModel::mount_height)
      .def_property_readonly("mount_forward", &CameraModel::mount_forward)
      .def_property_readonly("depth_range", &CameraModel::depth_range)
      .def_property_readonly("horizontal_fov", &CameraModel::HorizontalFov)
      .def(
          "ground_point",
          [](const CameraModel& c, double u, double v) -> py::object {
            if (auto p = c.GroundPoint(u, v)) {
              return py::make_tuple(p->x(), p->y());
            }
            return py::none();
          },
          py::arg("u"), py::arg("v"),
          "The ground point (x, y) in the body frame seen at pixel (u, v), "
          "or None above the horizon")
      .def(
          "project_ground",
          [](const CameraModel& c, double x, double y) -> py::object {
            if (auto p = c.ProjectGround({x, y})) {
              return py::make_tuple(p->x(), p->y());
            }
            return py::none();
          },
          py::arg("x"), py::arg("y"),
          "The image point (u, v) of ground point (x, y) of the body frame");
}

void BindRobot(py::module_& m) {
  py::class_<RobotSpec>(m, "RobotSpec", "The robot's limits and rates")
      .def_property_readonly("footprint",
                             [](const RobotSpec& r) {
                               return py::make_tuple(r.footprint.x(),
                                                     r.footprint.y());
                             })
      .def_readonly("v_max", &RobotSpec::v_max)
      .def_readonly("omega_max", &RobotSpec::omega_max)
      .def_readonly("a_max", &RobotSpec::a_max)
      .def_readonly("alpha_max", &RobotSpec::alpha_max)
      .def_readonly("physics_rate", &RobotSpec::physics_rate)
      .def_readonly("control_rate", &RobotSpec::control_rate);
  py::class_<PlannerContext>(m, "PlannerContext",
                             "What a planner knows when an episode starts")
      .def_readonly("camera", &PlannerContext::camera)
      .def_readonly("robot", &PlannerContext::robot)
      .def_readonly("control_dt", &PlannerContext::control_dt);
}

}  // namespace

void BindObservation(py::module_& m) {
  BindTrace(m);
  BindCamera(m);
  BindRobot(m);
  using O = PyObservation;
  py::class_<O>(m, "Observation",
                "What a planner sees at one control tick; the images are "
                "read-only views valid during act() only")
      .def_property_readonly(
          "mask",
          [](py::object self) {
            return ImageView(self.cast<O&>().get().mask, self);
          },
          "uint8 (H, W): 255 navigable, 0 not; None unless needed")
      .def_property_readonly(
          "labels",
          [](py::object self) {
            return ImageView(self.cast<O&>().get().labels, self);
          },
          "uint8 (H, W) class ids; None unless needed")
      .def_property_readonly(
          "depth",
          [](py::object self) {
            return ImageView(self.cast<O&>().get().depth, self);
          },
          "float32 (H, W) metres along the optical axis, 0 = no return")
      .def_property_readonly(
          "scan",
          [](py::object self) {
            return ScanView(self.cast<O&>().get().scan, self);
          },
          "float32 (beams,) laser ranges in metres from the sensor, beam k "
          "at bearing scan_angles[k]; inf: no return, NaN: a dropout; None "
          "unless needs() names \"laser\"")
      .def_property_readonly(
          "scan_angles",
          [](const O& o) -> py::object {
            const LaserScan* scan = o.get().scan;
            if (scan == nullptr) {
              return py::none();
            }
            std::vector<double> angles(scan->ranges.size());
            for (size_t k = 0; k < angles.size(); ++k) {
              angles[k] = scan->spec.angle(static_cast<int>(k));
            }
            return py::array_t<double>(angles.size(), angles.data());
          },
          "float64 (beams,) each beam's bearing in the body frame, rad")
      .def_property_readonly(
          "goal",
          [](const O& o) {
            const auto& g = o.get().goal_body;
            return py::make_tuple(g.x(), g.y());
          },
          "The goal (x forward, y left) in the body frame")
      .def_property_readonly("goal_tolerance",
                             [](const O& o) { return o.get().goal_tolerance; })
      .def_property_readonly("v", [](const O& o) { return o.get().v; })
      .def_property_readonly("omega", [](const O& o) { return o.get().omega; })
      .def_property_readonly("time", [](const O& o) { return o.get().time; })
      .def_property_readonly("dt", [](const O& o) { return o.get().dt; })
      .def_property_readonly(
          "camera", [](const O& o) { return o.get().camera; },
          py::return_value_policy::reference)
      .def_property_readonly("robot", [](const O& o) { return o.get().robot; })
      .def_property_readonly(
          "trace", [](const O& o) { return o.trace(); },
          py::return_value_policy::reference,
          "A Trace to fill when the harness records this tick, else None");
}

}  // namespace povbench
