#include "calls.h"

#include <chrono>
#include <cmath>
#include <mutex>

namespace lynxstack::python {

py::object ToPython(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::ordered_json::value_t::null:
      return py::none();
    case nlohmann::ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::ordered_json::value_t::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case nlohmann::ordered_json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::ordered_json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(ToPython(v));
      return std::move(out);
    }
    case nlohmann::ordered_json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = ToPython(value);
      return std::move(out);
    }
    default:  // binary, discarded: never written by the library
      return py::none();
  }
}

namespace {

std::timed_mutex& SolverMutex() {
  static std::timed_mutex mutex;
  return mutex;
}

}  // namespace

SolverLock::SolverLock(bool interruptible) {
  for (;;) {
    {
      py::gil_scoped_release release;
      if (SolverMutex().try_lock_for(std::chrono::milliseconds(50))) return;
    }
    // Not yet: Python's signals may end the wait (PyErr_CheckSignals acts
    // on the main thread only, where Python handles them).
    if (interruptible && PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
}

SolverLock::~SolverLock() { SolverMutex().unlock(); }

bool StopOnSigint::Applies() {
  const py::module_ threading = py::module_::import("threading");
  const py::module_ signal = py::module_::import("signal");
  return threading.attr("current_thread")().is(threading.attr("main_thread")()) &&
         signal.attr("getsignal")(signal.attr("SIGINT")).is(signal.attr("default_int_handler"));
}

StopOnSigint::StopOnSigint(bool active) : active_(active) {
  if (!active_) return;
  ClearStopRequest();
  struct sigaction on_sigint {};
  on_sigint.sa_handler = [](int) { RequestStop(); };
  sigemptyset(&on_sigint.sa_mask);
  ::sigaction(SIGINT, &on_sigint, &previous_);
}

StopOnSigint::~StopOnSigint() {
  if (!active_) return;
  ::sigaction(SIGINT, &previous_, nullptr);
  ClearStopRequest();
}

bool StopOnSigint::stopped() const { return active_ && StopRequested(); }

void RegisterExceptions() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Stopped&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

}  // namespace lynxstack::python
