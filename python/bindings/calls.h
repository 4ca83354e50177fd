#pragma once

// What every call of _lynxstack into the library shares:
//  - results as Python objects: the JSON the command prints, converted
//    value for value (a non-finite number is None, as the command's JSON
//    writes null);
//  - one lock for the solvers: MUMPS, Ipopt's linear solver in Debian, keeps
//    global state and is not thread-safe, so a process runs one match, one
//    series, one batch, one calibration or one Simulator tick at a time.
//    Calls from several Python threads wait for the lock, the GIL released,
//    and run one after another;
//  - Ctrl-C: on the interpreter's main thread, SIGINT asks the library to
//    stop (core/stop_request.h), and the call raises KeyboardInterrupt.

#include <pybind11/pybind11.h>
#include <signal.h>

#include <mutex>
#include <nlohmann/json.hpp>
#include <utility>

#include "lynxstack/core/stop_request.h"

namespace lynxstack::python {

namespace py = pybind11;

py::object ToPython(const nlohmann::ordered_json& j);

std::mutex& SolverMutex();

// While alive (on the interpreter's main thread, where Python handles
// signals, and while SIGINT is Python's KeyboardInterrupt): SIGINT
// requests a stop instead of waiting for the interpreter, which the call
// does not return to while it runs; Python's handler comes back after.
class StopOnSigint {
 public:
  StopOnSigint();
  ~StopOnSigint();
  StopOnSigint(const StopOnSigint&) = delete;
  StopOnSigint& operator=(const StopOnSigint&) = delete;
  // Whether a stop was asked for (also as the call ended: the interrupt
  // is not lost).
  bool stopped() const;

 private:
  bool active_ = false;
  struct sigaction previous_ {};
};

// Runs f() with the GIL released and the solvers' lock held; f must touch
// no Python object.
template <typename F>
auto WithSolvers(F&& f) {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(SolverMutex());
  return std::forward<F>(f)();
}

// As WithSolvers, interruptible by Ctrl-C on the main thread: a stop asked
// for meanwhile raises KeyboardInterrupt (the library's Stopped).
template <typename F>
auto Interruptible(F&& f) {
  StopOnSigint stop;
  auto result = WithSolvers(std::forward<F>(f));
  if (stop.stopped()) throw Stopped();
  return result;
}

// Registers the translation of the library's exceptions: BadRequest (and
// std::invalid_argument) to ValueError, Stopped to KeyboardInterrupt.
void RegisterExceptions();

}  // namespace lynxstack::python
