// The parts of the Python extension defined outside module.cc, and what they share.
#pragma once

#include <pybind11/pybind11.h>

#include <unistd.h>

#include <optional>
#include <utility>

#include "common/interruption.h"

namespace quadcert::python {

/// quadcert._quadcert.margins and .roa (python/analysis_bindings.cc).
void bind_analyses(pybind11::module_& mod);
/// quadcert._quadcert.read_ulog (python/ulog_bindings.cc).
void bind_ulog(pybind11::module_& mod);

/// Runs f() with the GIL released, under a common/interruption.h scope whose check takes the GIL
/// and asks Python for pending signals: a Ctrl-C (KeyboardInterrupt) stops f at its next
/// interruption point — a step of a simulation, a box of the prover, a sample of a direct check,
/// a task of the process pool or its wait for the workers — and is raised here, with nothing
/// returned. Forked workers never call the check (the pool clears it; the pid test is a second
/// guard). A signal that arrives after the last check is raised when f returns.
template <class F>
auto interruptible(F&& f) {
  namespace py = pybind11;
  using R = decltype(f());
  const pid_t parent = ::getpid();
  std::optional<R> out;
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    InterruptionScope scope([parent] {
      if (::getpid() != parent) return false;
      py::gil_scoped_acquire gil;
      return PyErr_CheckSignals() != 0;  // the KeyboardInterrupt stays set on this thread
    });
    try {
      out.emplace(f());
    } catch (const Interrupted&) {
      interrupted = true;
    }
  }
  if (interrupted || PyErr_Occurred() != nullptr || PyErr_CheckSignals() != 0) throw py::error_already_set();
  return std::move(*out);
}

}  // namespace quadcert::python
