#pragma once

#include "planners/api/observation.h"
#include "planners/api/planner.h"
#include "planners/api/trace.h"
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace povbench {

// What a Python planner's act(obs) receives: the harness's observation,
// its images as read-only numpy views of the harness's own buffers (no
// copy), valid during the call only; and, when the harness records this
// tick, a trace to fill (else obs.trace is None).
class PyObservation {
 public:
  PyObservation(const Observation* observation, PlannerTrace* trace)
      : observation_(observation), trace_(trace) {}

  const Observation& get() const;
  PlannerTrace* trace() const { return trace_; }
  // Ends the view: later access raises instead of reading freed memory.
  void Expire() { observation_ = nullptr; }

 private:
  const Observation* observation_;
  PlannerTrace* trace_;
};

// A read-only numpy view of `image` (CV_8U or CV_32F, 2-D) kept alive by
// `owner`; None when the image is empty.
pybind11::object ImageView(const cv::Mat& image, pybind11::handle owner);

void BindObservation(pybind11::module_& m);

}  // namespace povbench
