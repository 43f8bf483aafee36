// Conversions, the Python driver and signals of the Python module (common.hpp).
#include <cmath>
#include <csignal>
#include <vector>

#include "common.hpp"
#include "io/diagnostics.hpp"
#include "io/interrupt.hpp"

namespace iwdsim::python {

namespace {

py::array_t<double> array_of(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

/// Per wheel (model order) the field `f` of the outputs' wheels.
template <typename F>
py::array_t<double> per_wheel(const core::Outputs& out, int n, F f) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = f(out.wheel[static_cast<std::size_t>(i)]);
  return array_of(v);
}

py::dict outputs_dict(const core::Outputs& out, int n) {
  py::dict d;
  using W = core::WheelOutputs;
  d["fz_n"] = per_wheel(out, n, [](const W& w) { return w.fz_n; });
  d["fx_n"] = per_wheel(out, n, [](const W& w) { return w.fx_n; });
  d["fy_n"] = per_wheel(out, n, [](const W& w) { return w.fy_n; });
  d["slip"] = per_wheel(out, n, [](const W& w) { return w.slip; });
  d["slip_x"] = per_wheel(out, n, [](const W& w) { return w.slip_x; });
  d["h"] = per_wheel(out, n, [](const W& w) { return w.h; });
  d["motor_torque_nm"] = per_wheel(out, n, [](const W& w) { return w.motor_torque_nm; });
  d["motor_speed_radps"] = per_wheel(out, n, [](const W& w) { return w.motor_speed_radps; });
  d["motor_loss_w"] = per_wheel(out, n, [](const W& w) { return w.motor_loss_w; });
  d["wheel_torque_nm"] = per_wheel(out, n, [](const W& w) { return w.wheel_torque_nm; });
  d["brake_torque_nm"] = per_wheel(out, n, [](const W& w) { return w.brake_torque_nm; });
  d["derate_factor"] = per_wheel(out, n, [](const W& w) { return w.derate_factor; });
  d["mu"] = per_wheel(out, n, [](const W& w) { return w.mu; });
  d["f"] = per_wheel(out, n, [](const W& w) { return w.f; });
  d["steer_rad"] = per_wheel(out, n, [](const W& w) { return w.steer_rad; });
  d["q_rad_w"] = out.q_rad_w;
  d["ax_mps2"] = out.ax_mps2;
  d["ay_mps2"] = out.ay_mps2;
  d["grade"] = out.grade;
  d["lifted_wheels"] = out.lifted_wheels;
  d["battery_power_w"] = out.battery_power_w;
  d["battery_loss_w"] = out.battery_loss_w;
  d["battery_torque_scale"] = out.battery_torque_scale;
  return d;
}

double number_of(py::handle v, const char* name) {
  if (PyFloat_CheckExact(v.ptr())) return PyFloat_AS_DOUBLE(v.ptr());  // the common case, fast
  if (v.is_none()) return 0.0;
  try {
    return v.cast<double>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(name) + ": found " + py::repr(v).cast<std::string>() +
                          "; allowed a number");
  }
}

void check_range(double v, const char* name, double lo, double hi) {
  if (!(v >= lo && v <= hi))  // NaN fails
    throw py::value_error(std::string(name) + ": found " +
                          py::repr(py::float_(v)).cast<std::string>() + "; allowed a number in [" +
                          py::repr(py::float_(lo)).cast<std::string>() + ", " +
                          py::repr(py::float_(hi)).cast<std::string>() + "]");
}

core::DriverInput checked(double h, double steer, double brake) {
  // The driver inputs' rule of docs/interface.md "Errors".
  check_range(h, "motor_command", -1.0, 1.0);
  check_range(steer, "steer_wheel_rad", -20.0, 20.0);
  check_range(brake, "brake", 0.0, 1.0);
  return {h, steer, brake};
}

/// The Python exception kept by poll_signals (GIL held whenever it is touched).
struct Pending {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
};
Pending g_pending;

}  // namespace

py::dict state_dict(const core::StateView& y) {
  py::dict d;
  d["vx_mps"] = y.vx_mps();
  d["vy_mps"] = y.vy_mps();
  d["yaw_rate_radps"] = y.yaw_rate_radps();
  d["x_m"] = y.x_m();
  d["y_m"] = y.y_m();
  d["yaw_rad"] = y.yaw_rad();
  d["distance_m"] = y.distance_m();
  d["speed_mps"] = y.speed_mps();
  std::vector<double> w;
  for (int i = 0; i < y.n_wheels(); ++i) w.push_back(y.wheel_omega_radps(i));
  d["wheel_omega_radps"] = array_of(w);
  if (y.has_cooling()) {
    std::vector<double> c;
    for (int k = 0; k < y.n_coolant_nodes(); ++k) c.push_back(y.coolant_node_k(k));
    d["coolant_node_k"] = array_of(c);  // T1, T2[motors], T3, T4
  }
  if (y.has_windings()) {
    std::vector<double> wi, st;
    for (int i = 0; i < y.n_motors(); ++i) {
      wi.push_back(y.winding_k(i));
      st.push_back(y.stator_k(i));
    }
    d["winding_k"] = array_of(wi);
    d["stator_k"] = array_of(st);
  }
  if (y.has_battery()) d["battery_soc"] = y.battery_soc();
  const double* p = y.data();
  d["vector"] = array_of(std::vector<double>(p, p + y.layout().size));
  return d;
}

namespace {

py::dict route_dict(double s, double length_m, const core::RoadPoint& p) {
  py::dict r;
  r["s_m"] = s;
  r["length_m"] = length_m;
  r["curvature_per_m"] = p.curvature_per_m;
  r["grade"] = p.grade;
  r["mu"] = p.mu;
  r["f"] = p.f;
  r["bank_rad"] = p.bank_rad;
  return r;
}

py::list wheel_names(const core::VehicleModel& m) {
  py::list names;
  for (const auto& w : m.wheels()) names.append(w.name);
  return names;
}

}  // namespace

py::dict observation_dict(const core::Observation& o) {
  // The mapping a Python driver gets, every section built: one builder for both.
  py::object names = o.model ? py::object(wheel_names(*o.model)) : py::object(py::none());
  return PyObservation(o, std::move(names)).to_dict();
}

PyObservation::PyObservation(const core::Observation& o, py::object wheel_names)
    : t_s_(o.t_s),
      frame_s_(o.frame_s),
      frame_(o.frame),
      y_(o.state.data(), o.state.data() + o.state.layout().size),
      layout_(o.state.layout()),
      wheels_(std::move(wheel_names)) {
  if (o.outputs && o.model) {
    has_outputs_ = true;
    n_wheels_ = static_cast<int>(o.model->wheels().size());
    outputs_ = *o.outputs;
  }
  if (o.route) {
    has_route_ = true;
    s_m_ = o.state.distance_m();
    length_m_ = o.route->length_m();
    road_ = o.route->at(s_m_);
  }
}

bool PyObservation::has(const std::string& key) const {
  if (key == "t_s" || key == "frame_s" || key == "frame" || key == "state") return true;
  if (key == "outputs") return has_outputs_;
  if (key == "route") return has_route_;
  if (key == "wheels") return !wheels_.is_none();
  return false;
}

std::vector<std::string> PyObservation::keys() const {
  std::vector<std::string> k;
  for (const char* key : {"t_s", "frame_s", "frame", "state", "outputs", "route", "wheels"})
    if (has(key)) k.emplace_back(key);
  return k;
}

py::object PyObservation::get(const std::string& key) {
  if (key == "t_s") return py::float_(t_s_);
  if (key == "frame_s") return py::float_(frame_s_);
  if (key == "frame") return py::int_(frame_);
  if (key == "state") {
    if (!state_) state_ = state_dict(core::StateView(y_.data(), layout_));
    return state_;
  }
  if (key == "outputs" && has_outputs_) {
    if (!out_) out_ = outputs_dict(outputs_, n_wheels_);
    return out_;
  }
  if (key == "route" && has_route_) {
    if (!route_) route_ = route_dict(s_m_, length_m_, road_);
    return route_;
  }
  if (key == "wheels" && !wheels_.is_none()) return wheels_;
  throw py::key_error(key);
}

py::dict PyObservation::to_dict() {
  py::dict d;
  for (const std::string& k : keys()) d[py::str(k)] = get(k);
  return d;
}

namespace {

/// Per-wheel commands from a sequence of `n_wheels` numbers, each in [−1, 1]; the single command
/// becomes their mean (the inputs' column h, docs/model.md §2.2).
void wheel_commands_into(py::handle v, int n_wheels, core::DriverInput& in) {
  const char* name = "wheel_commands";
  if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
    throw py::value_error(std::string(name) + ": found " + py::repr(v).cast<std::string>() +
                          "; allowed a sequence of " + std::to_string(n_wheels) +
                          " numbers, one per wheel (1L, 1R, 2L, ...)");
  const auto seq = py::reinterpret_borrow<py::sequence>(v);
  if (static_cast<int>(seq.size()) != n_wheels)
    throw py::value_error(std::string(name) + ": found " + std::to_string(seq.size()) +
                          " numbers; allowed " + std::to_string(n_wheels) +
                          ", one per wheel (1L, 1R, 2L, ...)");
  double sum = 0.0;
  for (int i = 0; i < n_wheels; ++i) {
    const std::string item = std::string(name) + "[" + std::to_string(i) + "]";
    const double h = number_of(seq[static_cast<std::size_t>(i)], item.c_str());
    check_range(h, item.c_str(), -1.0, 1.0);
    in.wheel_command[static_cast<std::size_t>(i)] = h;
    sum += h;
  }
  in.n_wheel_commands = n_wheels;
  in.motor_command = sum / n_wheels;
}

}  // namespace

core::DriverInput input_from(py::handle h, int n_wheels) {
  static const char* const kNames[] = {"motor_command", "steer_wheel_rad", "brake",
                                       "wheel_commands"};
  double v[3] = {0.0, 0.0, 0.0};
  bool given[4] = {false, false, false, false};
  py::object wheels;
  const auto take = [&](int i, py::handle value) {
    given[i] = !value.is_none();
    if (i == 3)
      wheels = py::reinterpret_borrow<py::object>(value);
    else
      v[i] = number_of(value, kNames[i]);
  };
  if (py::isinstance<py::dict>(h)) {
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(h)) {
      const std::string k = py::str(key);
      int i = 0;
      while (i < 4 && k != kNames[i]) ++i;
      if (i == 4)
        throw py::value_error("driver input: found the key '" + k +
                              "'; allowed motor_command, steer_wheel_rad, brake, wheel_commands");
      take(i, value);
    }
  } else {
    int found = 0;
    for (int i = 0; i < 4; ++i)
      if (py::hasattr(h, kNames[i])) {
        take(i, h.attr(kNames[i]));
        ++found;
      }
    if (found == 0)
      throw py::value_error("driver input: found " + py::repr(h).cast<std::string>() +
                            "; allowed a dict (or an object) of motor_command, "
                            "steer_wheel_rad, brake, wheel_commands");
  }
  if (given[0] && given[3])
    throw py::value_error(
        "driver input: found both motor_command and wheel_commands; allowed one of them");
  core::DriverInput in = checked(v[0], v[1], v[2]);
  if (given[3]) wheel_commands_into(wheels, n_wheels, in);
  return in;
}

core::DriverInput input_from(const py::object& motor_command, const py::object& steer_wheel_rad,
                             const py::object& brake, const py::object& wheel_commands,
                             int n_wheels) {
  if (!motor_command.is_none() && !wheel_commands.is_none())
    throw py::value_error("step: found both motor_command and wheel_commands; allowed one of them");
  core::DriverInput in =
      checked(number_of(motor_command, "motor_command"),
              number_of(steer_wheel_rad, "steer_wheel_rad"), number_of(brake, "brake"));
  if (!wheel_commands.is_none()) wheel_commands_into(wheel_commands, n_wheels, in);
  return in;
}

py::dict input_dict(const core::DriverInput& in) {
  py::dict d;
  d["motor_command"] = in.motor_command;
  d["steer_wheel_rad"] = in.steer_wheel_rad;
  d["brake"] = in.brake;
  if (in.n_wheel_commands > 0)
    d["wheel_commands"] = array_of(std::vector<double>(
        in.wheel_command.begin(), in.wheel_command.begin() + in.n_wheel_commands));
  return d;
}

PyDriver::PyDriver(py::object obj) : obj_(std::move(obj)), method_(obj_.attr("input")) {}

PyDriver::~PyDriver() {
  if (!Py_IsInitialized()) {
    obj_.release();  // the interpreter is gone: nothing to give back
    method_.release();
    wheels_.release();
    return;
  }
  py::gil_scoped_acquire gil;
  method_ = py::object();
  wheels_ = py::object();
  obj_ = py::object();
}

core::DriverInput PyDriver::command(const core::Observation& obs) {
  py::gil_scoped_acquire gil;
  if (!wheels_ && obs.model) wheels_ = wheel_names(*obs.model);
  const py::object answer =
      method_(py::cast(PyObservation(obs, wheels_ ? wheels_ : py::object(py::none()))));
  return input_from(answer, obs.model ? obs.model->layout().n_wheels : 0);
}

std::string PyDriver::describe() const {
  py::gil_scoped_acquire gil;
  return "python " + py::str(py::type::of(obj_).attr("__name__")).cast<std::string>();
}

std::unique_ptr<core::Driver> PyDriver::clone() const {
  py::gil_scoped_acquire gil;
  return std::make_unique<PyDriver>(obj_);
}

sim::Session::DriverFactory driver_factory(const py::object& obj) {
  if (obj.is_none()) return {};
  if (!py::hasattr(obj, "input"))
    throw py::type_error("driver: found " + py::repr(obj).cast<std::string>() +
                         "; allowed an object with a method input(observation)");
  return [obj](const core::VehicleModel&, const std::shared_ptr<const core::Route>&) {
    py::gil_scoped_acquire gil;
    return std::unique_ptr<core::Driver>(std::make_unique<PyDriver>(obj));
  };
}

void poll_signals() {
  if (PyErr_CheckSignals() == 0) return;
  if (!g_pending.type) PyErr_Fetch(&g_pending.type, &g_pending.value, &g_pending.traceback);
  PyErr_Clear();
  io::request_interrupt(SIGINT);
}

void SignalPoller::operator()() {
  if (++calls % every != 0) return;
  py::gil_scoped_acquire gil;
  poll_signals();
}

void raise_pending_signal() {
  if (!g_pending.type) return;
  io::clear_interrupt();
  PyErr_Restore(g_pending.type, g_pending.value, g_pending.traceback);
  g_pending = {};
  throw py::error_already_set();
}

void drop_pending_signal() {
  if (!g_pending.type) return;
  Py_XDECREF(g_pending.type);
  Py_XDECREF(g_pending.value);
  Py_XDECREF(g_pending.traceback);
  g_pending = {};
  io::clear_interrupt();
}

io::Overrides overrides_from(const py::dict& d) {
  io::Overrides o;
  const py::object dumps = py::module_::import("json").attr("dumps");
  io::Diagnostics empty;
  for (const auto& [key, value] : d) {
    if (py::str(key).cast<std::string>().empty()) {
      empty.add({"load_scenario", "overrides", 0, "no key ('')",
                 "KEY.PATH: value, as --set KEY.PATH=VALUE takes it"});
      continue;
    }
    std::string text;
    if (py::isinstance<py::bool_>(value))
      text = value.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::str>(value))
      text = value.cast<std::string>();
    else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))
      text = py::repr(value).cast<std::string>();
    else  // lists and mappings as JSON, which YAML's flow style reads
      text = dumps(value).cast<std::string>();
    o.emplace_back(py::str(key).cast<std::string>(), text);
  }
  if (!empty.empty()) throw io::InputError(empty);
  return o;
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace iwdsim::python
