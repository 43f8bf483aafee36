// timeseries.csv recorder (docs/interface.md).
#include "io/timeseries_recorder.hpp"

#include <fmt/format.h>

#include "core/units.hpp"
#include "io/number_format.hpp"
#include "sim/schema.hpp"

namespace iwdsim::io {

namespace {

// Ten significant digits (io/number_format.hpp: an empty cell for a number that is not finite).
void add(std::string& line, double x) {
  if (!line.empty()) line += ',';
  append_csv_number(line, x, 10);
}

// Shortest round-trip form, so that a replay reproduces the inputs bit for bit.
void add_input(std::string& line, const core::DriverInput& in) {
  for (double x : {in.motor_command, in.steer_wheel_rad, in.brake}) {
    line += ',';
    append_csv_number(line, x);
  }
}

}  // namespace

TimeseriesRecorder::TimeseriesRecorder(const std::filesystem::path& file,
                                       const core::VehicleModel& model, const core::Driver& driver,
                                       long frames_per_row)
    : file_(file), frames_per_row_(frames_per_row) {
  const auto names = driver.channel_names();
  channels_.resize(names.size());
  std::string h;
  for (const auto& c : sim::schema::timeseries_columns(model, names)) {
    if (!h.empty()) h += ',';
    h += c;
  }
  file_.stream() << h << "\n";
}

void TimeseriesRecorder::on_frame_start(const sim::FrameStart& f) {
  if (f.index % frames_per_row_ == 0) write_row(f);
}

void TimeseriesRecorder::on_finish(const sim::FrameStart& last) {
  write_row(last);
}

void TimeseriesRecorder::write_row(const sim::FrameStart& f) {
  const core::StateView& y = f.state;
  const core::Outputs& out = f.outputs();
  line_.clear();
  for (double x : {f.t_s, y.distance_m(), y.x_m(), y.y_m(), y.yaw_rad(), y.vx_mps(), y.vy_mps(),
                   y.yaw_rate_radps(), core::mps_to_kmh(y.speed_mps())})
    add(line_, x);
  const core::DriverInput& in = *f.input;
  add_input(line_, in);
  for (int i = 0; i < y.n_wheels(); ++i) {
    const auto& w = out.wheel[static_cast<std::size_t>(i)];
    for (double x :
         {y.wheel_omega_radps(i), w.motor_torque_nm, core::radps_to_rpm(w.motor_speed_radps),
          w.fz_n, w.fx_n, w.fy_n, w.slip, w.motor_loss_w})
      add(line_, x);
  }
  if (y.has_cooling()) {
    for (int k = 0; k < y.n_coolant_nodes(); ++k) add(line_, core::k_to_c(y.coolant_node_k(k)));
    add(line_, out.q_rad_w);
    if (y.has_windings())
      for (int k = 0; k < y.n_motors(); ++k) {
        add(line_, core::k_to_c(y.winding_k(k)));
        add(line_, core::k_to_c(y.stator_k(k)));
      }
    if (y.has_inverters())
      for (int k = 0; k < y.n_motors(); ++k) {
        add(line_, core::k_to_c(y.inverter_plate_k(k)));
        add(line_, core::k_to_c(y.inverter_coolant_k(k)));
      }
  }
  if (y.has_battery()) {
    add(line_, y.battery_soc());
    add(line_, out.battery_power_w * 1e-3);
    add(line_, out.battery_loss_w * 1e-3);
    add(line_, out.battery_torque_scale);
  }
  f.driver->channels(channels_.data());
  for (double x : channels_) add(line_, x);
  line_ += '\n';
  file_.stream() << line_;
}

std::any TimeseriesRecorder::save() const {
  return static_cast<std::streamoff>(file_.stream().tellp());
}

void TimeseriesRecorder::restore(const std::any& saved) {
  file_.stream().seekp(std::any_cast<std::streamoff>(saved));
}

InputsRecorder::InputsRecorder(const std::filesystem::path& file) : file_(file) {
  file_.stream() << "t_s,h,steer_wheel_rad,brake\n";
}

void InputsRecorder::on_frame_start(const sim::FrameStart& f) {
  line_.clear();
  add(line_, f.t_s);
  add_input(line_, *f.input);
  line_ += '\n';
  file_.stream() << line_;
}

std::any InputsRecorder::save() const {
  return static_cast<std::streamoff>(file_.stream().tellp());
}

void InputsRecorder::restore(const std::any& saved) {
  file_.stream().seekp(std::any_cast<std::streamoff>(saved));
}

}  // namespace iwdsim::io
