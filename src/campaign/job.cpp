// One job of a campaign (docs/campaigns.md "Jobs").
#include "campaign/job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/units.hpp"
#include "io/batch.hpp"
#include "io/csv.hpp"
#include "io/interrupt.hpp"
#include "io/number_format.hpp"
#include "io/scenario.hpp"
#include "report/report.hpp"
#include "sim/session.hpp"

namespace iwdsim::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The hottest winding of any motor over the run (the winding model's states; none without it).
class WindingPeak final : public sim::FrameObserver {
 public:
  void on_frame_end(const sim::FrameEnd& f) override {
    if (!f.state.has_windings()) return;
    for (int m = 0; m < f.state.n_motors(); ++m) max_k = std::max(max_k, f.state.winding_k(m));
  }
  double max_k = -std::numeric_limits<double>::infinity();
};

/// Figures of a finished run, in figure_defs() order.
std::vector<double> figures_of(const sim::RunResult& r, double winding_max_k) {
  double peak_t = 0, rms_t = 0, peak_p = 0;
  for (const auto& m : r.duty.motors) {
    peak_t = std::max(peak_t, m.peak_torque_nm);
    rms_t = std::max(rms_t, m.rms_torque_nm);
    peak_p = std::max(peak_p, m.peak_power_w);
  }
  std::vector<double> f = {r.distance_m,
                           r.duration_s,
                           core::mps_to_kmh(r.average_speed_mps()),
                           core::mps_to_kmh(r.max_speed_mps),
                           r.kwh_per_km(),
                           peak_t,
                           rms_t,
                           peak_p / 1e3};
  const std::size_t windows = analysis::Config{}.windows_s.size();
  for (std::size_t w = 0; w < windows; ++w) {
    double best = kNaN;
    for (const auto& m : r.duty.motors)
      if (w < m.windows.size() && m.windows[w].full)
        best = std::isnan(best) ? m.windows[w].max_rms_torque_nm
                                : std::max(best, m.windows[w].max_rms_torque_nm);
    f.push_back(best);
  }
  const bool cooled = r.heat.has_value();
  f.push_back(cooled ? r.duty.cooling.max_motor_outlet_c : kNaN);
  f.push_back(std::isfinite(winding_max_k) ? core::k_to_c(winding_max_k) : kNaN);
  f.push_back(cooled ? r.duty.cooling.required_eps_cmin_wpk : kNaN);
  f.push_back(static_cast<double>(r.warnings.size()));
  return f;
}

using io::csv_field;  // io/csv.hpp: quoted (RFC 4180) when it holds a comma, a quote or a line
                      // break

}  // namespace

const std::vector<FigureDef>& figure_defs() {
  static const std::vector<FigureDef> defs = [] {
    std::vector<FigureDef> d = {
        {"distance_m", "distance driven [m]"},
        {"duration_s", "duration [s]"},
        {"average_speed_kmh", "average speed [km/h]"},
        {"max_speed_kmh", "top speed [km/h]"},
        {"energy_kwh_per_km", "motor electric energy [kWh/km]"},
        {"peak_torque_nm", "peak motor torque |T| [N·m]"},
        {"rms_torque_nm", "RMS motor torque over the run [N·m]"},
        {"peak_power_kw", "peak motor power [kW]"},
    };
    // S2 ratings: one column per analysis window (analysis::Config::windows_s), names fixed.
    static const std::vector<std::string> names = [] {
      std::vector<std::string> n;
      for (double w : analysis::Config{}.windows_s)
        n.push_back(fmt::format("s2_{}s_rms_torque_nm", w));
      return n;
    }();
    static const std::vector<std::string> labels = [] {
      std::vector<std::string> n;
      for (double w : analysis::Config{}.windows_s)
        n.push_back(fmt::format("S2 {} s rating: RMS torque [N·m]", w));
      return n;
    }();
    for (std::size_t i = 0; i < names.size(); ++i)
      d.push_back({names[i].c_str(), labels[i].c_str()});
    d.push_back({"max_motor_outlet_c", "peak motor-outlet coolant temperature [°C]"});
    d.push_back({"max_winding_c", "peak winding temperature [°C]"});
    d.push_back({"required_eps_cmin_wpk", "radiator need ε·C_min [W/K]"});
    d.push_back({"warnings", "run-check warnings"});
    return d;
  }();
  return defs;
}

JobResult run_job(const Plan& plan, const Job& j, sim::HandlingMaps& maps,
                  const std::filesystem::path& keep_dir, const JobDriverFactory& make_driver) {
  const auto t0 = std::chrono::steady_clock::now();
  JobResult out;
  out.index = j.index;
  io::Overrides o = job_overrides(plan, j);
  if (!keep_dir.empty()) o.pop_back();  // the base scenario's output rate: a full run's files
  const io::Scenario s = io::load_scenario(plan.scenario_path, o, j.seed);
  WindingPeak winding;
  // The session's factory of the caller's driver, which notes what the driver says it is.
  sim::Session::DriverFactory factory;
  if (make_driver)
    factory = [&](const core::VehicleModel& model,
                  const std::shared_ptr<const core::Route>& route) {
      std::unique_ptr<core::Driver> d = make_driver(s, model, route);
      out.driver = d->describe();
      return d;
    };
  try {
    sim::RunResult r;
    if (keep_dir.empty()) {
      std::optional<sim::Session> made;
      if (factory)
        made.emplace(s, factory);
      else
        made.emplace(s, maps);
      sim::Session& session = *made;
      session.add_observer(winding);
      while (!session.done()) {
        session.step();
        io::throw_if_interrupted();
      }
      r = session.finish();
    } else {
      io::BatchOptions opt;
      opt.handling_maps = &maps;
      opt.before_commit = [](const std::filesystem::path& dir) { report::write_report(dir); };
      opt.observers.push_back(&winding);
      opt.make_driver = factory;
      r = io::run_batch(s, keep_dir, opt).result;
    }
    out.figures = figures_of(r, winding.max_k);
    out.stop_reason = r.stop_reason;
    out.histogram = r.duty.histogram_all;
    if (r.duty.verdict.active)
      for (const auto& c : r.duty.verdict.criteria)
        out.verdict.emplace_back(c.key, !c.judged ? kNotJudged : (c.meets ? kMeets : kFails));
  } catch (const core::NumericalError& e) {
    out.figures.assign(figure_defs().size(), kNaN);
    out.stop_reason = "numerical_failure";
    out.failure = fmt::format("{} at t = {:.3f} s", e.what(), e.t_s);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::string csv_header(const Plan& plan, const std::vector<std::string>& criteria) {
  std::string h = "job,point";
  for (const auto& k : plan.design_keys) h += "," + csv_field(k);
  h += ",road,seed";
  for (const auto& f : figure_defs()) h += std::string(",") + f.column;
  h += ",stop_reason";
  for (const auto& c : criteria) h += "," + csv_field("verdict_" + c);
  return h + "\n";
}

std::string csv_row(const Plan& plan, const JobResult& r,
                    const std::vector<std::string>& criteria) {
  const Job j = job_at(plan, r.index);
  std::string row = fmt::format("{},{}", j.index, j.point);
  for (const auto& k : plan.design_keys) {
    std::string v;
    for (const auto& kv : plan.points[j.point].values)
      if (kv.first == k) v = kv.second;
    row += "," + csv_field(v);
  }
  row += "," + csv_field(plan.roads.empty() ? std::string() : plan.roads[j.road]);
  row += fmt::format(",{}", j.seed);
  for (double x : r.figures) row += "," + io::csv_number(x);
  row += "," + csv_field(r.stop_reason);
  for (const auto& c : criteria) {
    const auto it = std::find_if(r.verdict.begin(), r.verdict.end(),
                                 [&](const auto& v) { return v.first == c; });
    row += it == r.verdict.end() || it->second == kNotJudged ? std::string(",")
                                                             : fmt::format(",{}", it->second);
  }
  return row + "\n";
}

nlohmann::json to_record(const JobResult& r) {
  nlohmann::json fig = nlohmann::json::array();
  for (double x : r.figures) fig.push_back(io::json_number(x));
  const auto& h = r.histogram;
  nlohmann::json rec = {{"job", r.index},
                        {"figures", fig},
                        {"stop_reason", r.stop_reason},
                        {"failure", r.failure},
                        {"wall_s", r.wall_s},
                        {"histogram",
                         {{"speed_max_radps", h.speed_max_radps},
                          {"torque_max_nm", h.torque_max_nm},
                          {"speed_bins", h.speed_bins},
                          {"torque_bins", h.torque_bins},
                          {"seconds", h.seconds}}}};
  if (!r.verdict.empty()) {  // only a rated motor's: other records keep their bytes
    nlohmann::json v = nlohmann::json::array();
    for (const auto& [key, meets] : r.verdict)
      v.push_back({{"criterion", key},
                   {"meets", meets == kNotJudged ? nlohmann::json() : nlohmann::json(meets)}});
    rec["verdict"] = std::move(v);
  }
  if (!r.driver.empty()) rec["driver"] = r.driver;  // only a caller's driver: others keep bytes
  return rec;
}

JobResult from_record(const io::JsonValue& j) {
  JobResult r;
  r.index = j.member("job").size(kMaxRecordJob);
  const io::JsonValue fig = j.member("figures");
  r.figures = fig.numbers(true);
  if (r.figures.size() != figure_defs().size())
    fig.refuse(fig.describe(), fmt::format("a list of {} figures", figure_defs().size()));
  const io::JsonValue stop = j.member("stop_reason");
  r.stop_reason = stop.string();
  if (r.stop_reason.empty()) stop.refuse("empty text", "the reason the job's run stopped");
  r.failure = j.member("failure").string();
  r.wall_s = j.member("wall_s").number();
  const io::JsonValue h = j.member("histogram");
  r.histogram.speed_max_radps = h.member("speed_max_radps").number();
  r.histogram.torque_max_nm = h.member("torque_max_nm").number();
  r.histogram.speed_bins = static_cast<int>(h.member("speed_bins").size(100000));
  r.histogram.torque_bins = static_cast<int>(h.member("torque_bins").size(100000));
  const io::JsonValue sec = h.member("seconds");
  r.histogram.seconds = sec.numbers();
  const std::size_t cells = static_cast<std::size_t>(r.histogram.speed_bins) *
                            static_cast<std::size_t>(r.histogram.torque_bins);
  if (r.histogram.seconds.size() != cells)
    sec.refuse(sec.describe(),
               fmt::format("a list of speed_bins × torque_bins = {} numbers", cells));
  if (const auto v = j.optional_member("verdict"))
    for (const io::JsonValue& c : v->array(1, kMaxRecordCriteria)) {
      const io::JsonValue key = c.member("criterion");
      std::string k = key.string();
      if (!is_key_path(k) || k.find('.') != std::string::npos || k.size() > 64)
        key.refuse(key.describe(),
                   "a criterion's summary.json key (letters, digits, '_'; at most 64)");
      for (const auto& seen : r.verdict)
        if (seen.first == k) key.refuse(key.describe(), "each criterion once");
      const io::JsonValue m = c.member("meets");
      const int meets = m.json().is_null() ? kNotJudged : static_cast<int>(m.integer(0, 1));
      r.verdict.emplace_back(std::move(k), meets);
    }
  if (const auto d = j.optional_member("driver")) {
    r.driver = d->string();
    if (r.driver.empty() || r.driver.size() > kMaxDriverText)
      d->refuse(d->describe(), fmt::format("the description of the job's driver (1 to {} "
                                           "characters)",
                                           kMaxDriverText));
  }
  return r;
}

}  // namespace iwdsim::campaign
