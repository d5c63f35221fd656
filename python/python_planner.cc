#include "python/python_planner.h"

#include <memory>
#include <stdexcept>
#include <thread>

#include "common/input_error.h"
#include "python/py_observation.h"

namespace povbench {

namespace py = pybind11;

namespace {

// A Python object that may be copied and dropped by threads that do not
// hold the GIL (registry entries are copied around freely): the last owner
// takes the GIL to release it.
using SharedPyObject = std::shared_ptr<py::object>;

SharedPyObject Share(py::object object) {
  return SharedPyObject(new py::object(std::move(object)), [](py::object* o) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete o;
    } else {
      o->release();  // The interpreter is gone, and with it the object.
      delete o;
    }
  });
}

// The sensors a planner's needs() names ("mask", "labels", "depth",
// "laser").
PlannerNeeds ReadNeeds(const py::object& instance) {
  PlannerNeeds needs;
  for (const py::handle item : instance.attr("needs")()) {
    const std::string name = py::str(item);
    if (name == "mask") {
      needs.mask = true;
    } else if (name == "labels") {
      needs.labels = true;
    } else if (name == "depth") {
      needs.depth = true;
    } else if (name == "laser") {
      needs.laser = true;
    } else {
      throw std::invalid_argument("needs() names \"" + name +
                                  "\"; known: mask, labels, depth, laser");
    }
  }
  return needs;
}

// Calls act(obs) on one instance; every call holds the GIL only while
// Python runs.
class PythonPlanner : public Planner {
 public:
  // Made under the GIL on the thread that will call it.
  PythonPlanner(SharedPyObject instance, PlannerNeeds needs)
      : instance_(std::move(instance)),
        act_(Share(instance_->attr("act"))),
        needs_(needs),
        thread_(std::this_thread::get_id()) {
    // Keeps this thread's Python thread state for the episode: otherwise
    // pybind11 makes and clears one at every call from a C++ thread.
    py::gil_scoped_acquire hold;
    hold.inc_ref();
  }

  ~PythonPlanner() override {
    py::gil_scoped_acquire gil;
    act_.reset();
    instance_.reset();
    if (thread_ == std::this_thread::get_id()) {
      gil.dec_ref();  // The hold of the constructor; the state goes with gil.
    }
  }

  PlannerNeeds needs() const override { return needs_; }

  Action Act(const Observation& observation, PlannerTrace* trace) override {
    py::gil_scoped_acquire gil;
    py::object view = py::cast(PyObservation(&observation, trace));
    // The view's arrays point into the harness's buffers: expire it
    // however act() ends, so a kept reference cannot read freed memory.
    struct Expiry {
      py::object& view;
      ~Expiry() { view.cast<PyObservation&>().Expire(); }
    } expiry{view};
    try {
      const py::object result = (*act_)(view);
      const py::sequence pair = result.cast<py::sequence>();
      if (pair.size() != 2) {
        throw std::runtime_error(
            "act() must return (v, omega), got a sequence of " +
            std::to_string(pair.size()));
      }
      return {pair[0].cast<double>(), pair[1].cast<double>()};
    } catch (py::error_already_set& e) {
      throw std::runtime_error(PythonErrorLine(e));
    } catch (const py::cast_error&) {
      throw std::runtime_error("act() must return (v, omega) as two numbers");
    }
  }

 private:
  SharedPyObject instance_;
  SharedPyObject act_;
  PlannerNeeds needs_;
  std::thread::id thread_;
};

std::string StrAttr(const py::object& cls, const char* name,
                    const std::string& fallback) {
  if (!py::hasattr(cls, name) || cls.attr(name).is_none()) {
    return fallback;
  }
  return py::str(cls.attr(name));
}

// The class's `params`: {name: (default, min, max, doc)}.
std::vector<ParamSpec> ReadParams(const py::object& cls,
                                  const std::string& origin) {
  std::vector<ParamSpec> specs;
  if (!py::hasattr(cls, "params")) {
    return specs;
  }
  for (const auto& [key, value] : cls.attr("params").cast<py::dict>()) {
    const std::string name = py::str(key);
    try {
      const py::tuple t = value.cast<py::tuple>();
      if (t.size() != 4) {
        throw py::cast_error();
      }
      specs.push_back(ParamSpec::Number(name, t[0].cast<double>(),
                                        t[1].cast<double>(),
                                        t[2].cast<double>(), py::str(t[3])));
    } catch (const py::cast_error&) {
      throw InputError(origin, "params." + name,
                       "expected (default, min, max, doc)");
    }
  }
  return specs;
}

py::dict ParamsDict(const ParamValues& values) {
  py::dict params;
  for (const auto& [name, value] : values.json().items()) {
    params[py::str(name)] = value.get<double>();
  }
  return params;
}

}  // namespace

std::string PythonErrorLine(const py::error_already_set& e) {
  const py::object format =
      py::module_::import("traceback").attr("format_exception_only");
  const py::list lines = format(e.type(), e.value());
  std::string line = py::str(lines[lines.size() - 1]);
  while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) {
    line.pop_back();
  }
  return line;
}

PlannerInfo PythonPlannerInfo(const py::object& cls,
                              const std::string& origin) {
  py::gil_scoped_acquire gil;
  const py::object base = py::module_::import("povbench").attr("Planner");
  if (!PyType_Check(cls.ptr()) || !PyObject_IsSubclass(cls.ptr(), base.ptr())) {
    throw InputError(origin, "", "not a subclass of povbench.Planner");
  }
  PlannerInfo info;
  info.type = StrAttr(cls, "name", StrAttr(cls, "__name__", ""));
  info.description = StrAttr(cls, "description", "A planner in Python");
  info.params = ReadParams(cls, origin);
  info.origin = origin;
  info.create = [cls = Share(cls)](const ParamValues& values,
                                   const PlannerContext& context) {
    py::gil_scoped_acquire gil;
    try {
      py::object instance = (*cls)(**ParamsDict(values));
      instance.attr("reset")(py::cast(context));
      const PlannerNeeds needs = ReadNeeds(instance);
      return std::unique_ptr<Planner>(
          std::make_unique<PythonPlanner>(Share(std::move(instance)), needs));
    } catch (py::error_already_set& e) {
      throw std::runtime_error(PythonErrorLine(e));
    }
  };
  return info;
}

}  // namespace povbench
