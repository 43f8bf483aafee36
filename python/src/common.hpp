// What the parts of the Python module share (docs/python.md): conversions between the core's
// types and Python objects, the Python driver, and the errors and signals between the two.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>

#include "core/driver.hpp"
#include "io/interrupt.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"

namespace iwdsim::python {

namespace py = pybind11;

// Binders of the module's parts, called by PYBIND11_MODULE (module.cpp).
void bind_errors(py::module_& m);
void bind_scenario(py::module_& m);
void bind_session(py::module_& m);
void bind_campaign(py::module_& m);

/// The observation a driver gets, as Python objects (copies): time, frame, the state by the
/// names of core::StateView, the outputs by the names of core::Outputs, the route where the
/// vehicle is.
py::dict observation_dict(const core::Observation& o);
/// The state by the names of core::StateView (SI units in every name; temperatures in K).
py::dict state_dict(const core::StateView& y);

/// A driver input from Python: a mapping or an object with any of motor_command,
/// steer_wheel_rad, brake (the core's names, core::DriverInput; absent ones 0), each checked
/// against the driver inputs' rule (docs/interface.md "Errors"), or wheel_commands in place of
/// motor_command: `n_wheels` numbers in [−1, 1] (docs/model.md §2.2). Throws py::value_error.
core::DriverInput input_from(py::handle h, int n_wheels);
/// The same from keyword values, each may be None (0; wheel_commands None: the single command).
core::DriverInput input_from(const py::object& motor_command, const py::object& steer_wheel_rad,
                             const py::object& brake, const py::object& wheel_commands,
                             int n_wheels);
py::dict input_dict(const core::DriverInput& in);

/// A Python object with `input(observation)` as a session's driver. Takes the GIL for each
/// frame; an exception it raises passes through the session (py::error_already_set) to the
/// caller, with its traceback. Its snapshot shares the Python object (whose own state a restore
/// does not rewind).
class PyDriver final : public core::Driver {
 public:
  explicit PyDriver(py::object obj);
  ~PyDriver() override;
  core::DriverInput command(const core::Observation& obs) override;
  std::string describe() const override;
  std::unique_ptr<core::Driver> clone() const override;

 private:
  py::object obj_;
  py::object method_;  // obj_.input, looked up once
  py::object wheels_;  // the wheel names, made at the first frame
};

/// What a Python driver's input() gets (iwdsim.Observation, docs/python.md "Python drivers"): a
/// read-only mapping with the keys of Session.observation, holding copies of the frame start's
/// state, outputs and road, whose sections ("state", "outputs", "route") are built as Python
/// objects when first read (a driver pays for what it reads, not for every array of the
/// vehicle). It may be kept after the frame: it refers to no memory of the session.
class PyObservation {
 public:
  PyObservation(const core::Observation& o, py::object wheel_names);
  /// The entry `key` (KeyError if it is none of keys()).
  py::object get(const std::string& key);
  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;
  /// Every entry, as Session.observation gives it.
  py::dict to_dict();

 private:
  double t_s_ = 0.0, frame_s_ = 0.0;
  long frame_ = 0;
  std::vector<double> y_;
  core::StateLayout layout_;
  bool has_outputs_ = false;
  int n_wheels_ = 0;
  core::Outputs outputs_;
  bool has_route_ = false;
  double s_m_ = 0.0, length_m_ = 0.0;
  core::RoadPoint road_;
  py::object wheels_;               // the wheel names (a list, shared by a driver's observations)
  py::object state_, out_, route_;  // built on first read
};

/// The session's driver factory for a Python driver `obj` (None: an empty factory, the scenario's
/// driver).
sim::Session::DriverFactory driver_factory(const py::object& obj);

/// With the GIL held: when a signal has arrived in the interpreter (PyErr_CheckSignals; the main
/// thread only), keeps its Python exception (KeyboardInterrupt) and asks the C++ checkpoints to
/// stop the run (io::request_interrupt): the run unwinds through its cleanup and the exception
/// is raised by rethrow_interrupt().
void poll_signals();
/// Acquires the GIL and polls every `every`-th call (for a C++ loop's per-frame callback).
struct SignalPoller {
  long every = 50;
  long calls = 0;
  void operator()();
};
/// With the GIL held, after C++ code that the checkpoints may have stopped: raises the kept
/// exception (py::error_already_set) if poll_signals() kept one.
void raise_pending_signal();

/// Forgets a kept exception and the interrupt it asked for (another exception won).
void drop_pending_signal();

/// Calls `f` with the GIL released (C++ runs beside other Python threads), then raises an
/// exception poll_signals() kept; io::Interrupted passes to the module's translator
/// (KeyboardInterrupt), any other exception drops the kept one.
template <typename F>
auto without_gil(F f) -> decltype(f()) {
  std::optional<decltype(f())> r;
  try {
    py::gil_scoped_release nogil;
    r.emplace(f());
  } catch (const io::Interrupted&) {
    throw;
  } catch (...) {
    drop_pending_signal();
    throw;
  }
  raise_pending_signal();
  return std::move(*r);
}

/// overrides={KEY.PATH: value} as --set takes them: the value as YAML scalar or flow text.
io::Overrides overrides_from(const py::dict& d);

/// A JSON text as Python objects (json.loads).
py::object json_loads(const std::string& text);

}  // namespace iwdsim::python
