// The extension iwdsim._iwdsim (docs/python.md): errors and scenarios here, sessions and runs in
// session.cpp, campaigns in campaign.cpp. It installs no signal handler (io/interrupt.hpp): the
// interpreter keeps its own, so Ctrl-C raises KeyboardInterrupt.
#include <filesystem>

#include "common.hpp"
#include "core/motor.hpp"
#include "core/simulator.hpp"
#include "io/build_info.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"

namespace iwdsim::python {

namespace {

py::list diagnostics_list(const io::Diagnostics& d) {
  py::list l;
  for (const io::Diagnostic& x : d.items()) {
    py::dict e;
    e["file"] = x.file;
    e["line"] = x.line;
    e["column"] = x.column;
    e["key_path"] = x.key_path;
    e["found"] = x.found;
    e["allowed"] = x.allowed;
    e["text"] = x.to_string();
    l.append(e);
  }
  return l;
}

/// Raises the exception class `type` with the message `message` and the attributes `attrs`.
void raise_with(const py::object& type, const std::string& message, const py::dict& attrs) {
  py::object e = type(message);
  for (const auto& [k, v] : attrs) py::setattr(e, k, v);
  PyErr_SetObject(type.ptr(), e.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  // Subclasses of ValueError and ArithmeticError, so that generic handlers catch them too.
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<core::NumericalError> numerical_error(m, "NumericalError",
                                                             PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      // The lines of exit status 2, one per problem (docs/interface.md "Errors").
      std::string text = e.diagnostics().to_string();
      while (!text.empty() && text.back() == '\n') text.pop_back();
      py::dict a;
      a["diagnostics"] = diagnostics_list(e.diagnostics());
      a["lines"] = py::str(text).attr("split")("\n");
      raise_with(input_error, text, a);
    } catch (const core::NumericalError& e) {
      py::dict a;
      a["t_s"] = e.t_s;
      a["state"] = state_dict(e.view());
      a["input"] = input_dict(e.input);
      a["test"] = e.test;
      a["reason"] = std::string(e.what());
      const std::string where = e.test.empty() ? "" : " in " + e.test;
      raise_with(
          numerical_error,
          "numerical failure" + where + " at t = " + std::to_string(e.t_s) + " s: " + e.what(), a);
    } catch (const io::Interrupted&) {
      // A checkpoint stopped the run after poll_signals() asked it to: the interpreter's own
      // exception (KeyboardInterrupt), else the signal's.
      try {
        raise_pending_signal();
      } catch (const py::error_already_set& kept) {
        py::error_already_set copy = kept;
        copy.restore();
        return;
      }
      io::clear_interrupt();
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

namespace {

/// The seed argument of load_scenario: None, or a whole number in a route seed's range, as
/// `--seed` takes it (src/cli/cmd_run.cpp parse_seed); anything else is io::InputError.
std::optional<std::uint64_t> seed_from(const py::object& v) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v)) {
    const py::int_ n = v.cast<py::int_>();
    if (n >= py::int_(0) && n <= py::int_(io::kMaxSeed)) return v.cast<std::uint64_t>();
  }
  io::Diagnostics d;
  d.add(
      {"load_scenario", "seed", 0, py::repr(v).cast<std::string>(),
       "a whole number in [0, " + std::to_string(io::kMaxSeed) + "] (as a scenario's route.seed)"});
  throw io::InputError(d);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<sim::Scenario, std::shared_ptr<sim::Scenario>>(
      m, "Scenario", "A validated scenario (sim::Scenario): iwdsim.load_scenario, from_dict")
      .def_readonly("file", &sim::Scenario::file, "the file (or name) it was read from")
      .def_readonly("seed", &sim::Scenario::seed, "seed of the generated route")
      .def_readonly("route_description", &sim::Scenario::route_description)
      .def_readonly("resolved", &sim::Scenario::resolved,
                    "the scenario's YAML and its vehicle's after the overrides")
      .def_property_readonly("vehicle_name", [](const sim::Scenario& s) { return s.vehicle.name; })
      .def_property_readonly(
          "driver_type",
          [](const sim::Scenario& s) { return std::string(sim::driver_kind_name(s.driver.type)); })
      .def_property_readonly("frame_s", [](const sim::Scenario& s) { return s.solver.frame_s; })
      .def_property_readonly("output_rate_hz",
                             [](const sim::Scenario& s) { return s.output.rate_hz; })
      .def_property_readonly(
          "motor_max_speed_radps",
          [](const sim::Scenario& s) { return s.vehicle.motor.max_speed_radps; },
          "the motor's top speed omega_max [rad/s]")
      .def(
          "motor_torque_limit_nm",
          [](const sim::Scenario& s, const py::array_t<double>& omega_radps, bool generating) {
            // The envelope of docs/model.md §2.1 (core::motor_torque_limit_nm) at each speed.
            const auto w = omega_radps.unchecked<1>();
            py::array_t<double> out(w.shape(0));
            auto o = out.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < w.shape(0); ++i)
              o(i) = core::motor_torque_limit_nm(s.vehicle.motor, w(i), generating);
            return out;
          },
          py::arg("motor_speed_radps"), py::arg("generating") = false,
          "the motor's torque limit [N m] at each motor speed [rad/s] (docs/model.md §2.1)")
      .def("__repr__", [](const sim::Scenario& s) {
        return "<iwdsim.Scenario " + s.file + ": " + s.vehicle.name + ", " + s.route_description +
               ">";
      });
  m.def(
      "_load_scenario",
      [](const std::string& path, const py::dict& overrides, const py::object& seed_arg) {
        const io::Overrides o = overrides_from(overrides);
        const std::optional<std::uint64_t> seed = seed_from(seed_arg);
        py::gil_scoped_release nogil;
        return std::make_shared<sim::Scenario>(io::load_scenario(path, o, seed));
      },
      py::arg("path"), py::arg("overrides"), py::arg("seed") = py::none());
  m.def(
      "_scenario_from_text",
      [](const std::string& text, const std::string& name, const std::string& dir,
         const py::dict& overrides) {
        const io::Overrides o = overrides_from(overrides);
        py::gil_scoped_release nogil;
        return std::make_shared<sim::Scenario>(io::load_scenario_text(text, name, dir, o));
      },
      py::arg("text"), py::arg("name"), py::arg("dir"), py::arg("overrides"));
  m.def(
      "version", [] { return std::string(io::version()); }, "iwdsim's version");
  m.def(
      "build_id", [] { return std::string(io::build_id()); }, "the build id (io/build_info.hpp)");
}

}  // namespace iwdsim::python

PYBIND11_MODULE(_iwdsim, m) {
  m.doc() = "iwdsim's C++ library (docs/python.md); import the package iwdsim";
  iwdsim::python::bind_errors(m);
  iwdsim::python::bind_scenario(m);
  iwdsim::python::bind_session(m);
  iwdsim::python::bind_campaign(m);
}
