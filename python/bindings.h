// The parts of the Python extension defined outside module.cc.
#pragma once

#include <pybind11/pybind11.h>

namespace quadcert::python {

/// quadcert._quadcert.margins and .roa (python/analysis_bindings.cc).
void bind_analyses(pybind11::module_& mod);

}  // namespace quadcert::python
