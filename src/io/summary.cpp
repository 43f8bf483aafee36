// summary.json (docs/interface.md "summary.json").
#include "io/summary.hpp"

#include <cmath>

#include "core/units.hpp"
#include "io/analysis_output.hpp"
#include "sim/schema.hpp"

namespace iwdsim::io {

nlohmann::json summary_json(const sim::RunResult& r) {
  namespace k = sim::schema::summary;
  using nlohmann::json;
  constexpr double kwh = 1.0 / 3.6e6;  // per J
  json j;
  j[k::kScenario] = r.scenario_file;
  j[k::kRoute] = r.route_description;
  j[k::kSeed] = r.seed;
  j[k::kDriver] = r.driver;
  j[k::kStopReason] = r.stop_reason;
  if (r.convergence)
    j[k::kConvergence] = {{"converged", r.convergence->converged},
                          {"distance_m", r.convergence->distance_m},
                          {"window_m", r.convergence->window_m},
                          {"tolerance_kmh", r.convergence->tolerance_kmh}};
  j[k::kDistance] = r.distance_m;
  j[k::kDuration] = r.duration_s;
  j[k::kAverageSpeed] = core::mps_to_kmh(r.average_speed_mps());
  j[k::kMaxSpeed] = core::mps_to_kmh(r.max_speed_mps);
  const sim::EnergyBalance& eb = r.energy;
  j[k::kEnergy] = {{"motor_mech_kwh", r.motors.mech_j * kwh},
                   {"motor_elec_kwh", r.motors.elec_j * kwh},
                   {"regen_kwh", r.motors.regen_j * kwh},
                   {"loss_kwh", r.motors.loss_j * kwh},
                   {"kwh_per_km", r.kwh_per_km()},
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
  const analysis::CoolingResults& cool = r.duty.cooling;
  if (r.heat) {
    j[k::kCoolant] = {{"max_motor_outlet_c", cool.max_motor_outlet_c},
                      {"max_radiator_c", cool.max_t4_c},
                      {"heat_stored_kwh", r.heat->stored_j * kwh},
                      {"heat_balance_error", r.heat->relative_error}};
  } else {  // no cooling loop: the analysis's figures of the (absent) coolant, rounded
    j[k::kCoolant] = {{"max_motor_outlet_c", significant(cool.max_motor_outlet_c)},
                      {"max_radiator_c", significant(cool.max_t4_c)}};
  }
  if (r.battery) {  // vehicles with a battery only: other summaries stay as they were
    const sim::BatteryResult& b = *r.battery;
    j[k::kBattery] = {{"capacity_kwh", b.capacity_j * kwh},
                      {"soc_initial", b.soc_initial},
                      {"soc_final", b.soc_final},
                      {"soc_lowest", b.soc_lowest},
                      {"drawn_kwh", b.drawn_j * kwh},
                      {"discharged_kwh", b.discharged_j * kwh},
                      {"charged_kwh", b.charged_j * kwh},
                      {"loss_kwh", b.loss_j * kwh},
                      {"auxiliary_kwh", b.auxiliary_j * kwh},
                      {"kwh_per_km", r.battery_kwh_per_km()},
                      {"balance_error", b.relative_error}};
  }
  if (r.duty_config.derating) {  // vehicles that derate only: other summaries stay as they were
    json per = json::object();
    for (const analysis::UnitResults& u : r.duty.motors)
      per[u.name] = {{"time_derated_s", u.derated_s},
                     {"max_torque_cut_nm", u.max_torque_cut_nm},
                     {"torque_cut_nms", u.torque_cut_nms}};
    j[k::kDerating] = {{"time_derated_s", r.duty.derated_any_s},
                       {"torque_cut", "(1 - derate factor) * envelope limit at the motor's speed"},
                       {"motors", std::move(per)}};
  }
  const core::SolverStats& st = r.solver;
  j[k::kSolver] = {{"steps", st.steps},
                   {"rejected_steps", st.rejected_steps},
                   {"rhs_evals", st.rhs_evals},
                   {"frames", st.frames},
                   {"wall_s", st.wall_s},
                   {"realtime_factor", st.wall_s > 0 ? r.duration_s / st.wall_s : 0.0}};
  add_analysis(j, r.duty, r.duty_config);
  j[k::kVehicle]["name"] = r.vehicle_name;
  j[k::kWarnings] = r.warnings;  // an array, empty when every check of the run passed
  if (r.drive_quality) {         // trace runs only: other runs' summaries stay as they were
    const analysis::DriveQuality& q = *r.drive_quality;
    auto terms = [](const analysis::DriveTerms& t) {
      return json{{"cycle_energy_kj", t.cycle_energy_j * 1e-3},
                  {"distance_m", t.distance_m},
                  {"abs_speed_change_mps", t.abs_speed_change},
                  {"inertial_work_kj", t.inertial_work_j * 1e-3}};
    };
    j[k::kDriveQuality] = {{"er_pct", q.er_pct},
                           {"dr_pct", q.dr_pct},
                           {"eer_pct", q.eer_pct},
                           {"ascr_pct", q.ascr_pct},
                           {"iwr_pct", q.iwr_pct},
                           {"rmsse_kmh", core::mps_to_kmh(q.rmsse_mps)},
                           {"rmsse_mph", q.rmsse_mps / 0.44704},
                           {"time_outside_band_s", q.time_outside_band_s},
                           {"band_excursions", q.band_excursions},
                           {"worst_excursion_kmh", core::mps_to_kmh(q.worst_excursion_mps)},
                           {"samples", q.samples},
                           {"road_load",
                            {{"a_n", r.road_load.a_n},
                             {"b_n_per_mps", r.road_load.b_nspm},
                             {"c_n_per_mps2", r.road_load.c_ns2pm2},
                             {"mass_eff_kg", r.road_load.mass_eff_kg}}},
                           {"driven", terms(q.driven)},
                           {"target", terms(q.target)}};
  }
  return j;
}

}  // namespace iwdsim::io
