// Batch runs: frame loop, recorder and summary (SPEC §5, §8).
#include "io/batch.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <deque>

#include "analysis/duty.hpp"
#include "core/motor.hpp"
#include "core/units.hpp"
#include "io/analysis_output.hpp"
#include "io/csv.hpp"
#include "io/route_export.hpp"
#include "road/route_geometry.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;
using core::kEnergyStates;

EnergyBalance energy_balance(const core::VehicleModel& m, const std::vector<double>& y0,
                             const std::vector<double>& y1) {
  const int e = m.layout().energy;
  auto d = [&](int k) { return y1[e + k] - y0[e + k]; };
  EnergyBalance b;
  b.motor_mech_j = d(core::kEMotorMech);
  b.kinetic_change_j = m.kinetic_energy_j(y1.data()) - m.kinetic_energy_j(y0.data());
  b.gear_j = d(core::kEGearLoss);
  b.rolling_j = d(core::kERolling);
  b.aero_j = d(core::kEAero);
  b.slip_j = d(core::kESlip);
  b.turning_j = d(core::kETurning);
  b.grade_j = d(core::kEGrade);
  b.brake_j = d(core::kEBrake);
  const double sinks[] = {b.kinetic_change_j, b.gear_j,    b.rolling_j, b.aero_j,
                          b.slip_j,           b.turning_j, b.grade_j,   b.brake_j};
  double out = 0, throughput = std::fabs(b.motor_mech_j);
  for (double x : sinks) {
    out += x;
    throughput += std::fabs(x);
  }
  b.residual_j = b.motor_mech_j - out;
  b.relative_error = throughput > 0 ? b.residual_j / (0.5 * throughput) : 0.0;
  return b;
}

namespace {

std::string num(double x) {
  return fmt::format("{:.10g}", x);
}

}  // namespace

BatchResult run_batch(const Scenario& s, const fs::path& out_dir, const BatchOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  fs::create_directories(out_dir);
  const core::VehicleModel model(s.vehicle, s.environment);
  const core::StateLayout& L = model.layout();
  const auto& wheels = model.wheels();
  core::Simulator sim(model, *s.route, s.solver, model.initial_state(s.initial_speed_mps));
  auto driver = make_driver(s);
  const std::vector<double> y0 = sim.state();

  double stop_distance = std::min(s.stop.distance_m, s.route->length_m());
  if (s.stop.convergence)
    stop_distance = std::min(stop_distance, s.stop.convergence->max_distance_m);
  const double stop_time = s.stop.time_s;
  if (!std::isfinite(stop_distance) && !std::isfinite(stop_time))
    throw std::runtime_error("the run has no end: give stop.distance_m or stop.time_s");

  // Recorder.
  std::unique_ptr<AtomicFile> ts;
  long frames_per_row = 0;
  if (s.output.rate_hz > 0) {
    frames_per_row = std::lround(1.0 / (s.output.rate_hz * s.solver.frame_s));
    ts = std::make_unique<AtomicFile>(out_dir / "timeseries.csv");
    std::string h =
        "t_s,s_m,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,speed_kmh,h,steer_wheel_rad,brake";
    for (const auto& w : wheels) {
      const std::string& n = w.name;
      h += fmt::format(
          ",omega_{0}_radps,motor_torque_{0}_nm,motor_speed_{0}_rpm,fz_{0}_n,fx_{0}_n,"
          "fy_{0}_n,slip_{0},motor_loss_{0}_w",
          n);
    }
    if (L.thermal >= 0) {
      h += ",t1_c";
      for (const auto& w : wheels)
        if (w.motor >= 0) h += ",t2_" + w.name + "_c";
      h += ",t3_c,t4_c,q_rad_w";
      if (L.winding >= 0)
        for (const auto& w : wheels)
          if (w.motor >= 0) h += ",t_winding_" + w.name + "_c,t_stator_" + w.name + "_c";
    }
    for (const auto& c : driver->channel_names()) h += "," + c;
    ts->stream() << h << "\n";
  }
  core::Outputs out;
  std::string line;
  std::vector<double> channels(driver->channel_names().size());
  auto record = [&](const core::DriverInput& in) {
    const auto& y = sim.state();
    sim.evaluate(out);
    line.clear();
    const double v = std::hypot(y[core::kVx], y[core::kVy]);
    for (double x : {sim.time_s(), y[core::kDistance], y[core::kX], y[core::kY], y[core::kYaw],
                     y[core::kVx], y[core::kVy], y[core::kYawRate], core::mps_to_kmh(v)}) {
      if (!line.empty()) line += ',';
      line += num(x);
    }
    // Inputs in shortest round-trip form, so that a replay reproduces them bit for bit.
    line += fmt::format(",{},{},{}", in.h, in.steer_wheel_rad, in.brake);
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      const auto& w = out.wheel[i];
      for (double x : {y[L.wheels + i], w.motor_torque_nm, core::radps_to_rpm(w.motor_speed_radps),
                       w.fz_n, w.fx_n, w.fy_n, w.slip, w.motor_loss_w}) {
        line += ',';
        line += num(x);
      }
    }
    if (L.thermal >= 0) {
      for (int k = 0; k < L.n_motors + 3; ++k) line += "," + num(core::k_to_c(y[L.thermal + k]));
      line += "," + num(out.q_rad_w);
      if (L.winding >= 0)
        for (int k = 0; k < 2 * L.n_motors; ++k) line += "," + num(core::k_to_c(y[L.winding + k]));
    }
    driver->channels(channels.data());
    for (double x : channels) line += "," + num(x);
    ts->stream() << line << "\n";
  };

  // The analysis sees every frame at full rate, whatever output.rate_hz says.
  analysis::DutyAnalyzer analyzer(analysis::make_config(s.vehicle, s.environment.ambient_c));
  analysis::FrameSample sample;
  sample.motors.resize(L.n_motors);
  sample.t2_c.resize(L.n_motors);
  double max_speed = 0, max_outlet_k = 0, max_radiator_k = 0;
  auto accumulate = [&](double dt) {
    sim.evaluate(out);
    const auto& y = sim.state();
    const double v = std::hypot(y[core::kVx], y[core::kVy]);
    max_speed = std::max(max_speed, v);
    sample.t_s = sim.time_s();
    sample.dt_s = dt;
    sample.speed_mps = v;
    sample.distance_m = y[core::kDistance];
    for (std::size_t i = 0; i < wheels.size(); ++i) {
      const int k = wheels[i].motor;
      if (k < 0) continue;
      const auto& w = out.wheel[i];
      sample.motors[k] = {w.motor_torque_nm, w.motor_speed_radps, w.motor_loss_w,
                          w.motor_torque_nm * w.motor_speed_radps + w.motor_loss_w};
    }
    if (L.thermal >= 0) {
      sample.t1_c = core::k_to_c(y[L.thermal]);
      for (int k = 0; k < L.n_motors; ++k) {
        sample.t2_c[k] = core::k_to_c(y[L.thermal + 1 + k]);
        max_outlet_k = std::max(max_outlet_k, y[L.thermal + 1 + k]);
      }
      sample.t3_c = core::k_to_c(y[L.thermal + L.n_motors + 1]);
      sample.t4_c = core::k_to_c(y[L.thermal + L.n_motors + 2]);
      sample.q_rad_w = out.q_rad_w;
      max_radiator_k = std::max(max_radiator_k, y[L.thermal + L.n_motors + 2]);
    }
    analyzer.add(sample);
  };

  // Running average speed v̄ = s/t sampled every metre, for the convergence stop.
  std::deque<std::pair<double, double>> running;  // (distance, v̄)
  double next_sample_m = 0.0;
  double converged_at_m = -1.0;
  auto converged = [&]() {
    if (!s.stop.convergence) return false;
    const ConvergenceSpec& c = *s.stop.convergence;
    const double d = sim.state()[core::kDistance], t = sim.time_s();
    if (d < next_sample_m || t <= 0) return false;
    next_sample_m = d + 1.0;
    running.emplace_back(d, d / t * 3.6);
    while (!running.empty() && running.front().first < d - c.window_m) running.pop_front();
    if (d < c.min_distance_m || d < c.window_m) return false;
    double lo = 1e300, hi = -1e300;
    for (const auto& p : running) {
      lo = std::min(lo, p.second);
      hi = std::max(hi, p.second);
    }
    if (hi - lo < c.tolerance_kmh) {
      converged_at_m = d;
      return true;
    }
    return false;
  };

  long frame = 0;
  auto last_progress = wall0;
  std::string stop_reason;
  core::DriverInput in;
  while (true) {
    const auto& y = sim.state();
    if (converged()) {
      stop_reason = fmt::format("running average speed settled within {:g} km/h over {:g} m",
                                s.stop.convergence->tolerance_kmh, s.stop.convergence->window_m);
      break;
    }
    if (y[core::kDistance] >= stop_distance) {
      if (s.stop.convergence && stop_distance >= s.stop.convergence->max_distance_m)
        stop_reason = "running average speed did not settle before convergence.max_distance_m";
      else
        stop_reason =
            s.route->length_m() <= s.stop.distance_m ? "end of route" : "distance reached";
      break;
    }
    if (sim.time_s() >= stop_time - 1e-9) {
      stop_reason = "time reached";
      break;
    }
    in = driver->command(sim);
    sim.set_input(in);
    if (ts && frame % frames_per_row == 0) record(in);
    sim.step_frame(in);
    ++frame;
    accumulate(s.solver.frame_s);
    if (opt.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - wall0 > std::chrono::seconds(1) &&
          now - last_progress > std::chrono::milliseconds(500)) {
        last_progress = now;
        double frac =
            std::isfinite(stop_distance) ? sim.state()[core::kDistance] / stop_distance : 0.0;
        if (std::isfinite(stop_time)) frac = std::max(frac, sim.time_s() / stop_time);
        opt.progress({sim.time_s(), sim.state()[core::kDistance], frac});
      }
    }
  }
  if (ts) {
    sim.set_input(in);
    record(in);  // the final state
  }

  const std::vector<double>& y1 = sim.state();
  const EnergyBalance eb = energy_balance(model, y0, y1);
  const int e = L.energy;
  const double kwh = 1.0 / 3.6e6;
  const double distance = y1[core::kDistance];
  const double duration = sim.time_s();
  core::SolverStats st = sim.stats();

  nlohmann::json j;
  j["scenario"] = s.file;
  j["route"] = s.route_description;
  j["seed"] = s.seed;
  j["stop_reason"] = stop_reason;
  if (s.stop.convergence) {
    j["convergence"] = {{"converged", converged_at_m >= 0},
                        {"distance_m", converged_at_m >= 0 ? converged_at_m : distance},
                        {"window_m", s.stop.convergence->window_m},
                        {"tolerance_kmh", s.stop.convergence->tolerance_kmh}};
  }
  j["distance_m"] = distance;
  j["duration_s"] = duration;
  j["average_speed_kmh"] = duration > 0 ? core::mps_to_kmh(distance / duration) : 0.0;
  j["max_speed_kmh"] = core::mps_to_kmh(max_speed);
  const double mech = (y1[e + core::kEMotorMech] - y0[e + core::kEMotorMech]) * kwh;
  j["energy"] = {
      {"motor_mech_kwh", mech},
      {"motor_elec_kwh", (y1[e + core::kEMotorElec] - y0[e + core::kEMotorElec]) * kwh},
      {"traction_kwh", (y1[e + core::kEMotorTraction] - y0[e + core::kEMotorTraction]) * kwh},
      {"regen_kwh", (y1[e + core::kEMotorRegen] - y0[e + core::kEMotorRegen]) * kwh},
      {"loss_kwh", (y1[e + core::kEMotorLoss] - y0[e + core::kEMotorLoss]) * kwh},
      {"kwh_per_km", distance > 0 ? (y1[e + core::kEMotorElec] - y0[e + core::kEMotorElec]) * kwh /
                                        (distance / 1e3)
                                  : 0.0},
      {"balance_error", eb.relative_error},
      {"balance",
       {{"kinetic_change_kwh", eb.kinetic_change_j * kwh},
        {"gear_loss_kwh", eb.gear_j * kwh},
        {"rolling_kwh", eb.rolling_j * kwh},
        {"aero_kwh", eb.aero_j * kwh},
        {"slip_kwh", eb.slip_j * kwh},
        {"turning_kwh", eb.turning_j * kwh},
        {"grade_kwh", eb.grade_j * kwh},
        {"friction_brake_kwh", eb.brake_j * kwh},
        {"residual_kwh", eb.residual_j * kwh}}}};
  if (L.thermal >= 0) {
    // Heat balance: motor heat = heat stored in coolant and motor nodes + heat rejected.
    const double loss_j = y1[e + core::kEMotorLoss] - y0[e + core::kEMotorLoss];
    const double stored_j = model.thermal_energy_j(y1.data()) - model.thermal_energy_j(y0.data());
    const double rejected_j = y1[e + core::kEHeatRejected] - y0[e + core::kEHeatRejected];
    const double scale = 0.5 * (std::fabs(loss_j) + std::fabs(stored_j) + std::fabs(rejected_j));
    j["coolant"] = {
        {"max_motor_outlet_c", core::k_to_c(max_outlet_k)},
        {"max_radiator_c", core::k_to_c(max_radiator_k)},
        {"heat_rejected_kwh", rejected_j * kwh},
        {"heat_stored_kwh", stored_j * kwh},
        {"heat_balance_error", scale > 0 ? (loss_j - stored_j - rejected_j) / scale : 0.0}};
  } else
    j["coolant"] = nullptr;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  j["solver"] = {
      {"steps", st.steps},         {"rejected_steps", st.rejected_steps},
      {"rhs_evals", st.rhs_evals}, {"frames", st.frames},
      {"wall_s", st.wall_s},       {"realtime_factor", st.wall_s > 0 ? duration / st.wall_s : 0.0}};

  // Motors, per-axle figures, windows, histograms, running average, cooling requirement.
  const analysis::Results results = analyzer.finish();
  merge_into_summary(j, results, analyzer.config());
  j["vehicle"]["name"] = s.vehicle.name;

  // The route as driven: geometry and road functions every metre, for the report and other tools.
  {
    road::RouteGeometry geometry(*s.route);
    const double length = std::min(s.route->length_m(), std::max(distance, 1.0) + 20.0);
    write_route_csv(out_dir / "route.csv", *s.route, geometry, length, 1.0);
  }
  if (ts) ts->commit();
  write_requirements_csv(out_dir / "requirements.csv", results, analyzer.config());
  write_file_atomic(out_dir / "summary.json", j.dump(2) + "\n");
  return {j, st, out_dir};
}

}  // namespace iwdsim::io
