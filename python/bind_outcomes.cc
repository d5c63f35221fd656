// The outcome table (report/outcome.h) for Python: povbench.Env decides
// from it whether an outcome terminates or truncates an episode, so that
// the Python list of outcomes is the C++ one.
#include <string>

#include "python/bind_all.h"
#include "report/outcome.h"
#include <pybind11/pybind11.h>

namespace povbench {

namespace py = pybind11;

void BindOutcomes(py::module_& m) {
  py::list outcomes;
  for (const OutcomeDef& o : kOutcomes) {
    py::dict row;
    row["name"] = std::string(o.name);
    row["label"] = std::string(o.label);
    row["env_end"] =
        o.env_end == EnvEnd::kTerminated ? "terminated" : "truncated";
    outcomes.append(row);
  }
  m.attr("OUTCOMES") = py::tuple(outcomes);
}

}  // namespace povbench
