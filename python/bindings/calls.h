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
//  - Ctrl-C: while a call on the interpreter's main thread holds the lock,
//    SIGINT asks the library to stop (core/stop_request.h) and the call
//    raises KeyboardInterrupt; while it waits for the lock, Python's own
//    handler stays and the wait ends with KeyboardInterrupt. The stop flag
//    is the process's: it is set only while the main thread's call holds
//    the lock, so it never stops another thread's call.

#include <pybind11/pybind11.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <utility>

#include "lynxstack/core/stop_request.h"

namespace lynxstack::python {

namespace py = pybind11;

py::object ToPython(const nlohmann::ordered_json& j);

// The solvers' lock, taken and given back with the GIL held: it waits
// with the GIL released; on the main thread a wait that is `interruptible`
// checks Python's signals every 50 ms (Ctrl-C: KeyboardInterrupt).
class SolverLock {
 public:
  explicit SolverLock(bool interruptible = true);
  ~SolverLock();
  SolverLock(const SolverLock&) = delete;
  SolverLock& operator=(const SolverLock&) = delete;
};

// While alive and `active`: SIGINT requests a stop instead of waiting for
// the interpreter, which the call does not return to while it runs;
// Python's handler comes back after. No Python code runs in it (it lives
// under the solvers' lock, where a collection could otherwise re-enter it).
class StopOnSigint {
 public:
  // Whether a call on this thread should be stopped so: on the
  // interpreter's main thread, where Python handles signals, while SIGINT
  // is Python's KeyboardInterrupt (a SIGINT ignored, or handled by the
  // program, stays as it is). Runs Python: call it before the lock.
  static bool Applies();
  explicit StopOnSigint(bool active);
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

// Runs f() with the solvers' lock held and the GIL released (called with
// the GIL held); f must touch no Python object.
template <typename F>
auto WithSolvers(F&& f) {
  SolverLock lock;
  py::gil_scoped_release release;
  return std::forward<F>(f)();
}

// As WithSolvers, and stopped by Ctrl-C on the main thread: a stop asked
// for while f runs raises KeyboardInterrupt (the library's Stopped).
template <typename F>
auto Interruptible(F&& f) {
  const bool applies = StopOnSigint::Applies();
  SolverLock lock;
  StopOnSigint stop(applies);
  auto result = [&] {
    py::gil_scoped_release release;
    return std::forward<F>(f)();
  }();
  if (stop.stopped()) throw Stopped();
  return result;
}

// Registers the translation of the library's Stopped to KeyboardInterrupt
// (BadRequest, a std::invalid_argument, is pybind11's ValueError already).
void RegisterExceptions();

}  // namespace lynxstack::python
