// The extension module povbench._povbench, for Python to import.
#include "python/bind_all.h"

PYBIND11_MODULE(_povbench, m) {
  povbench::BindAll(m);
}
