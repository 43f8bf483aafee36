// Automatic driver: the parameter table of AutoDriverParams and its validation (docs/model.md §7).
#include <string>

#include "driver/auto_driver.hpp"

namespace iwdsim::driver {

using core::Range;

// Fields: key (unit in the name), unit, member, allowed range, doc. Every key is optional: an
// absent one keeps the qualification's preset. Ranges: what a person (or a driving robot) can
// be, with room around the presets; times at most a minute (yaw_lag_s at most 10 s: each frame
// predicts the vehicle's answer in yaw_lag_s / frame_s steps), rates and gains at most 100 or
// 1000 per second.
const core::ParamTable<AutoDriverParams>& auto_driver_params() {
  using D = AutoDriverParams;
  // clang-format off
  static const core::ParamTable<D> t = {
      {.key = "reaction_s", .unit = "s", .member = &D::reaction_s, .range = Range::closed(0.0, 3.0),
       .doc = "τ, delay between perception and the controls"},
      {.key = "preview_s", .unit = "s", .member = &D::preview_s,
       .range = Range::closed(0.1, 10.0), .doc = "preview time of the steering target"},
      {.key = "preview_min_m", .unit = "m", .member = &D::preview_min_m,
       .range = Range::closed(0.5, 100.0),
       .doc = "shortest preview distance, about a vehicle length"},
      {.key = "k_mu", .unit = "-", .member = &D::k_mu, .range = Range::closed(0.05, 1.0),
       .doc = "largest share of the friction any wheel may use laterally"},
      {.key = "lateral_reserve", .unit = "-", .member = &D::lateral_reserve,
       .range = Range::closed(0.0, 0.9),
       .doc = "share of k_mu the speed plan keeps free: steady turns at k_mu (1 − reserve)"},
      {.key = "ay_max_mps2", .unit = "m/s²", .member = &D::ay_max_mps2,
       .range = Range::closed(0.1, 15.0), .doc = "lateral acceleration the driver accepts"},
      {.key = "a_dec_mps2", .unit = "m/s²", .member = &D::a_dec_mps2,
       .range = Range::closed(0.1, 10.0),
       .doc = "braking deceleration used to slow for what is ahead"},
      {.key = "v_max_kmh", .unit = "km/h", .member = &D::v_max_kmh,
       .range = Range::closed(1.0, 250.0), .doc = "highest speed the driver chooses"},
      {.key = "anticipation_s", .unit = "s", .member = &D::anticipation_s,
       .range = Range::closed(0.0, 10.0),
       .doc = "how far beyond τ the driver already slows for the plan"},
      {.key = "speed_gain_per_s", .unit = "1/s", .member = &D::speed_gain_per_s,
       .range = Range::closed(0.0, 100.0), .doc = "acceleration asked per m/s of speed error"},
      {.key = "resistance_s", .unit = "s", .member = &D::resistance_s,
       .range = Range::closed(0.01, 60.0),
       .doc = "time the driver takes to feel a change of resistance"},
      {.key = "speed_margin", .unit = "-", .member = &D::speed_margin,
       .range = Range::closed(0.0, 0.5), .doc = "share below the planned speed the driver holds"},
      {.key = "speed_margin_min_mps", .unit = "m/s", .member = &D::speed_margin_min_mps,
       .range = Range::closed(0.0, 10.0), .doc = "... and at least this much below it"},
      {.key = "brake_gain", .unit = "-", .member = &D::brake_gain, .range = Range::closed(0.0, 100.0),
       .doc = "friction brake per unit of force demand beyond full regeneration"},
      {.key = "pedal_rate_per_s", .unit = "1/s", .member = &D::pedal_rate_per_s,
       .range = Range::closed(0.1, 1000.0), .doc = "fastest change of h and of brake"},
      {.key = "steer_rate_radps", .unit = "rad/s", .member = &D::steer_rate_radps,
       .range = Range::closed(0.1, 100.0), .doc = "fastest steering-wheel speed"},
      {.key = "turn_observer_s", .unit = "s", .member = &D::turn_observer_s,
       .range = Range::closed(0.01, 60.0),
       .doc = "how fast the driver notices the vehicle turning more or less than expected"},
      {.key = "yaw_lag_s", .unit = "s", .member = &D::yaw_lag_s,
       .range = Range::closed(0.01, 10.0),
       .doc = "shortest answer time the driver allows the vehicle; the map's t95 where longer"},
  };
  // clang-format on
  return t;
}

std::vector<core::ParamProblem> check(const AutoDriverParams& p) {
  return core::check_fields(auto_driver_params(), p, "driver");
}

std::vector<std::string> validate(const AutoDriverParams& p) {
  return core::to_strings(check(p));
}

std::vector<core::ParamInfo> auto_driver_param_list() {
  std::vector<core::ParamInfo> novice, average, expert;
  core::list_fields(auto_driver_params(), auto_driver_preset("novice"), "driver", novice);
  core::list_fields(auto_driver_params(), auto_driver_preset("average"), "driver", average);
  core::list_fields(auto_driver_params(), auto_driver_preset("expert"), "driver", expert);
  for (std::size_t i = 0; i < average.size(); ++i) {
    const std::string& n = novice[i].default_value;
    const std::string& e = expert[i].default_value;
    if (n != average[i].default_value || e != average[i].default_value)
      average[i].default_value = n + " / " + average[i].default_value + " / " + e;
  }
  return average;
}

}  // namespace iwdsim::driver
