#pragma once

#include <pybind11/pybind11.h>

namespace povbench {

// Everything of the compiled module: InputError, observations, runs,
// environments, the outcome table, statistics.
void BindAll(pybind11::module_& m);
void BindEnv(pybind11::module_& m);
void BindOutcomes(pybind11::module_& m);
void BindStats(pybind11::module_& m);
void BindReport(pybind11::module_& m);

}  // namespace povbench
