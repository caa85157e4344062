// PythonStop: signals and the caller's stop() polled from a call that released the GIL.
#include "python_stop.hpp"

#include <utility>

namespace marsupial::python {

PythonStop::PythonStop(py::object stop)
    : stop_(std::move(stop)), next_poll_(std::chrono::steady_clock::now()) {}

StopCondition PythonStop::Condition() {
  return [this] { return Poll(); };
}

bool PythonStop::Poll() {
  if (stopped_) return true;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_poll_) return false;
  next_poll_ = now + kPollPeriod;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    error_.emplace();
    stopped_ = true;
    return true;
  }
  if (stop_.is_none()) return false;
  try {
    stopped_ = py::bool_(stop_());
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
    stopped_ = true;
  }
  return stopped_;
}

void PythonStop::RaiseIfFailed() {
  if (!error_) return;
  py::error_already_set error = std::move(*error_);
  error_.reset();
  throw error;
}

}  // namespace marsupial::python
