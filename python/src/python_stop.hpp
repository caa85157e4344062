// PythonStop: the stop condition of a long call made from Python with the GIL released.
#pragma once

#include <chrono>
#include <optional>

#include <pybind11/pybind11.h>

#include "marsupial/mission/stop_condition.hpp"

namespace marsupial::python {

namespace py = pybind11;

/// Stops a long call on a pending signal (Ctrl-C: KeyboardInterrupt) or when the caller's
/// `stop()` returns true. Polled from the calling thread with the GIL released; at most every
/// kPollPeriod it takes the GIL back to run Python's signal handlers (PyErr_CheckSignals) and
/// `stop`. Construct and destroy with the GIL held.
class PythonStop {
 public:
  static constexpr std::chrono::milliseconds kPollPeriod{50};

  explicit PythonStop(py::object stop = py::none());

  /// The condition to hand to the call; valid while this object lives.
  StopCondition Condition();
  /// With the GIL held, after the call: raises the exception a handler or `stop` raised.
  void RaiseIfFailed();

 private:
  bool Poll();

  py::object stop_;
  std::optional<py::error_already_set> error_;
  std::chrono::steady_clock::time_point next_poll_;
  bool stopped_ = false;
};

}  // namespace marsupial::python
