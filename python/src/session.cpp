// Sessions and runs of the Python module (docs/python.md): iwdsim.Session steps a sim::Session
// a frame at a time; iwdsim.run runs io::run_batch into a result folder, as `iwdsim run` does.
#include <filesystem>

#include "common.hpp"
#include "io/batch.hpp"
#include "io/diagnostics.hpp"
#include "io/output_path.hpp"
#include "io/summary.hpp"
#include "report/report.hpp"

namespace iwdsim::python {

namespace {

namespace fs = std::filesystem;

/// The handling maps of every session and run of the module, shared as a campaign's jobs share
/// theirs: sessions of one vehicle measure its map once. Bounded (sim::HandlingMaps: at most
/// kDefaultCapacity distinct vehicles, the least recently requested dropped first).
sim::HandlingMaps& module_maps() {
  static sim::HandlingMaps maps;
  return maps;
}

/// A batch run refuses a person at the controls, as `iwdsim run` does (src/cli/cmd_run.cpp).
void refuse_human(const sim::Scenario& s) {
  if (s.driver.type != sim::DriverKind::kHuman) return;
  io::Diagnostics d;
  d.add({s.file, "driver.type", s.driver.line, "'human'",
         "auto, open_loop or replay in a batch run (or a Python driver: driver=...); a person "
         "drives with `iwdsim drive " +
             s.file + "`"});
  throw io::InputError(d);
}

py::dict result_dict(const nlohmann::json& summary, const sim::RunResult& r) {
  py::dict d;
  d["summary"] = json_loads(summary.dump());
  py::list w;
  for (const auto& x : r.warnings) w.append(x);
  d["warnings"] = w;
  return d;
}

/// `iwdsim run` of `s` into `out` (with report.html when `report`), its driver `driver`'s when
/// given: the summary and the warnings.
py::dict run_into(const std::shared_ptr<sim::Scenario>& s, const std::string& out,
                  const py::object& driver, bool report) {
  if (driver.is_none()) refuse_human(*s);
  io::check_output_folder(out);  // before the simulation, as `iwdsim run` checks it
  io::BatchOptions opt;
  opt.handling_maps = &module_maps();
  opt.make_driver = driver_factory(driver);
  SignalPoller poll;
  opt.after_frame = [&poll] { poll(); };
  if (report) opt.before_commit = [](const fs::path& dir) { report::write_report(dir); };
  const io::BatchResult r = without_gil([&] { return io::run_batch(*s, out, opt); });
  return result_dict(r.summary, r.result);
}

/// A session held for Python: its result folder outlives it.
class PySession {
 public:
  PySession(std::shared_ptr<sim::Scenario> s, const py::object& driver, const py::object& out)
      : scenario_(std::move(s)), driver_(driver) {
    if (!out.is_none()) {
      const std::string dir = py::str(out).cast<std::string>();
      io::check_output_folder(dir);  // before the simulation, as `iwdsim run` checks it
      folder_ = std::make_unique<io::RunFolder>(dir);
    }
    const sim::Session::DriverFactory make = driver_factory(driver);
    without_gil([&] {
      session_ = make ? std::make_unique<sim::Session>(*scenario_, make)
                      : std::make_unique<sim::Session>(*scenario_, module_maps());
      return 0;
    });
    if (folder_) folder_->record(*session_);
  }
  ~PySession() {
    py::gil_scoped_release nogil;  // a Python driver's destructor takes the GIL itself
    session_.reset();
  }

  sim::Session& session() { return *session_; }

  void step(const py::object& h, const py::object& steer, const py::object& brake,
            const py::object& wheels) {
    if (session_->done())
      throw py::value_error("the session has ended (" + session_->stop_reason() +
                            "): restore a snapshot to go on");
    if (h.is_none() && steer.is_none() && brake.is_none() && wheels.is_none()) {
      without_gil([&] {
        session_->step();
        return 0;
      });
      return;
    }
    const core::DriverInput in =
        input_from(h, steer, brake, wheels, session_->simulator().model().layout().n_wheels);
    without_gil([&] {
      session_->step(in);
      return 0;
    });
  }

  /// step(*args, **kwargs) by the names of step() (the keyword arguments read without
  /// pybind11's per-name lookups: a frame's step is a few microseconds).
  void step_args(const py::args& args, const py::kwargs& kwargs) {
    static const char* const kNames[] = {"motor_command", "steer_wheel_rad", "brake",
                                         "wheel_commands"};
    const std::string allowed = "allowed motor_command, steer_wheel_rad, brake, wheel_commands";
    if (args.size() > 4)
      throw py::type_error("step: found " + std::to_string(args.size()) + " positional inputs; " +
                           allowed);
    PyObject* v[4] = {nullptr, nullptr, nullptr, nullptr};
    for (std::size_t i = 0; i < args.size(); ++i) v[i] = args[i].ptr();
    PyObject *key = nullptr, *value = nullptr;
    Py_ssize_t pos = 0;
    while (kwargs && PyDict_Next(kwargs.ptr(), &pos, &key, &value)) {
      int i = 0;
      while (i < 4 && PyUnicode_CompareWithASCIIString(key, kNames[i]) != 0) ++i;
      if (i == 4)
        throw py::type_error("step: found the input '" + py::str(key).cast<std::string>() + "'; " +
                             allowed);
      if (v[i])
        throw py::type_error(std::string("step: found ") + kNames[i] + " twice; allowed once");
      v[i] = value;
    }
    const auto obj = [](PyObject* p) {
      return p ? py::reinterpret_borrow<py::object>(p) : py::object(py::none());
    };
    step(obj(v[0]), obj(v[1]), obj(v[2]), obj(v[3]));
  }

  py::dict finish() {
    sim::RunResult r = without_gil([&] { return session_->finish(); });
    r.solver.wall_s = session_->wall_s();
    nlohmann::json j;
    py::object out = py::none();
    if (folder_) {
      j = without_gil([&] {
        return folder_->commit(*session_, r,
                               [](const fs::path& dir) { report::write_report(dir); });
      });
      out = py::str(folder_->out_dir().string());
      committed_ = true;
    } else {
      j = io::summary_json(r);
    }
    py::dict d = result_dict(j, r);
    d["out"] = out;
    return d;
  }
  bool committed() const { return committed_; }

 private:
  std::shared_ptr<sim::Scenario> scenario_;
  py::object driver_;
  std::unique_ptr<io::RunFolder> folder_;  // before the session: its recorder outlives it
  std::unique_ptr<sim::Session> session_;
  bool committed_ = false;
};

/// A session's snapshot, opaque to Python.
struct PySnapshot {
  sim::Session::Snapshot snap;
  double t_s = 0.0;
  long frames = 0;
};

}  // namespace

void bind_session(py::module_& m) {
  m.def(
      "_handling_maps_held", [] { return module_maps().measured(); },
      "how many vehicles' handling maps the module holds (at most its capacity)");
  m.def(
      "_handling_maps_capacity", [] { return module_maps().capacity(); },
      "how many vehicles' handling maps the module holds at most");
  m.def("_run", &run_into, py::arg("scenario"), py::arg("out"), py::arg("driver") = py::none(),
        py::arg("report") = true);
  py::class_<PyObservation>(m, "Observation",
                            "What a Python driver's input() gets: a read-only mapping with the "
                            "keys of Session.observation, each section built when first read")
      .def("__getitem__", &PyObservation::get, py::arg("key"))
      .def("__contains__", &PyObservation::has, py::arg("key"))
      .def("__len__", [](const PyObservation& o) { return o.keys().size(); })
      .def("__iter__", [](const PyObservation& o) { return py::iter(py::cast(o.keys())); })
      .def("keys", &PyObservation::keys)
      .def("values",
           [](PyObservation& o) {
             py::list v;
             for (const auto& k : o.keys()) v.append(o.get(k));
             return v;
           })
      .def("items",
           [](PyObservation& o) {
             py::list v;
             for (const auto& k : o.keys()) v.append(py::make_tuple(k, o.get(k)));
             return v;
           })
      .def(
          "get",
          [](PyObservation& o, const std::string& k, const py::object& otherwise) {
            return o.has(k) ? o.get(k) : otherwise;
          },
          py::arg("key"), py::arg("default") = py::none())
      .def("to_dict", &PyObservation::to_dict, "every entry as a dict (Session.observation's)")
      .def("__repr__", [](PyObservation& o) {
        return "<iwdsim.Observation at t = " + py::repr(o.get("t_s")).cast<std::string>() + " s>";
      });
  py::class_<PySnapshot>(m, "Snapshot", "Everything of a session that decides what comes next")
      .def_readonly("t_s", &PySnapshot::t_s)
      .def_readonly("frames", &PySnapshot::frames)
      .def("__repr__", [](const PySnapshot& s) {
        return "<iwdsim.Snapshot at t = " + std::to_string(s.t_s) + " s>";
      });
  py::class_<PySession>(m, "_Session")
      .def(py::init<std::shared_ptr<sim::Scenario>, py::object, py::object>(), py::arg("scenario"),
           py::arg("driver") = py::none(), py::arg("out") = py::none())
      .def("step", &PySession::step_args,
           "step(motor_command=None, steer_wheel_rad=None, brake=None, wheel_commands=None): one "
           "frame, with the session's driver when no input is given (docs/python.md)")
      .def_property_readonly(
          "observation", [](PySession& p) { return observation_dict(p.session().observation()); })
      .def("state_view",
           [](py::object self) {
             PySession& p = self.cast<PySession&>();
             const std::vector<double>& y = p.session().simulator().state();
             py::array_t<double> a(static_cast<py::ssize_t>(y.size()), y.data(), self);
             a.attr("setflags")(py::arg("write") = false);
             return a;
           })
      .def("snapshot",
           [](PySession& p) {
             return PySnapshot{p.session().snapshot(), p.session().time_s(), p.session().frames()};
           })
      .def("restore", [](PySession& p, const PySnapshot& s) { p.session().restore(s.snap); })
      .def("_finish", &PySession::finish)
      .def_property_readonly("_committed", &PySession::committed)
      .def(
          "_step_frames",
          [](PySession& p, long n) {
            // The benchmark's reference (python/bench/bench_step.py): n frames with the
            // session's driver stepped in C++, as a loop of step() from Python steps them.
            long k = 0;
            without_gil([&] {
              for (; k < n && !p.session().done(); ++k) p.session().step();
              return 0;
            });
            return k;
          },
          py::arg("n"))
      .def_property_readonly("done", [](PySession& p) { return p.session().done(); })
      .def_property_readonly("stop_reason", [](PySession& p) { return p.session().stop_reason(); })
      .def_property_readonly("time_s", [](PySession& p) { return p.session().time_s(); })
      .def_property_readonly("frames", [](PySession& p) { return p.session().frames(); })
      .def_property_readonly("progress", [](PySession& p) { return p.session().progress(); })
      .def_property_readonly("last_input",
                             [](PySession& p) { return input_dict(p.session().last_input()); })
      .def_property_readonly("driver_description",
                             [](PySession& p) { return p.session().driver().describe(); });
}

}  // namespace iwdsim::python
