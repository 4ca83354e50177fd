#pragma once

// The Simulator class of _lynxstack (simulator.cc).

#include <pybind11/pybind11.h>

namespace lynxstack::python {

namespace py = pybind11;

void BindSimulator(py::module_& m);

}  // namespace lynxstack::python
