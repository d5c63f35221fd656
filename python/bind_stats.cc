// The report's statistics for Python (povbench.stats), so that analyses of
// reports (scripts/make_claims) test pairs exactly as the reports do.
#include "python/bind_all.h"
#include "report/pair_estimates.h"
#include "report/stats.h"
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace povbench {

namespace py = pybind11;

void BindStats(py::module_& m) {
  m.def(
      "sign_flip_permutation_p",
      [](const std::vector<double>& differences, uint64_t seed, int draws,
         bool below) {
        return SignFlipPermutationP(differences, seed, draws,
                                    below ? Tail::kBelow : Tail::kTwoSided);
      },
      py::arg("differences"), py::arg("seed"), py::arg("draws") = 10000,
      py::arg("below") = false,
      "Paired sign-flip permutation test on per-pair differences "
      "(report/pair_estimates.h): two-sided, or one-sided below; exact up "
      "to 16 non-zero differences, else `draws` seeded random patterns.");
  m.def(
      "wilson_interval",
      [](int successes, int n) { return WilsonInterval(successes, n); },
      py::arg("successes"), py::arg("n"),
      "Wilson 95 % interval of a success rate.");
}

}  // namespace povbench
