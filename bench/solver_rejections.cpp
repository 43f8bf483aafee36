// Where the integrator's rejected steps come from (docs/performance.md §3): runs a scenario and,
// at every frame start, replays the error test of the first step the integrator is about to try
// (core::Simulator::probe_first_step). Prints, as Markdown, how often that first try fails against
// the rejections the integrator really had, which states' error estimates fail the test, and at
// what speed, longitudinal slip and input change.
//   build/release/bench/solver_rejections [scenario] [seed] [KEY=VALUE...]
// Default: scenarios/paper-8x8-soil.yaml, seed 1.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "io/scenario.hpp"
#include "sim/frame.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

namespace {

std::string state_name(const core::StateLayout& l, int i) {
  static const char* body[] = {"vx", "vy", "yaw rate", "x", "y", "yaw", "distance"};
  static const char* energy[] = {"E motor mech",   "E traction",  "E regen",   "E motor loss",
                                 "E motor elec",   "E gear loss", "E rolling", "E aero",
                                 "E slip",         "E turning",   "E grade",   "E brake",
                                 "E heat rejected"};
  if (i < core::kBodyStates) return body[i];
  if (i < l.wheels + l.n_wheels) return "wheel speed";
  if (l.thermal >= 0 && i < l.thermal + l.n_motors + 3) {
    const int k = i - l.thermal;
    if (k == 0) return "coolant T1";
    if (k <= l.n_motors) return "coolant T2 (motor)";
    return k == l.n_motors + 1 ? "coolant T3" : "coolant T4";
  }
  if (l.winding >= 0 && i < l.energy) return "winding/stator";
  return energy[i - l.energy];
}

struct Probe final : sim::FrameObserver {
  explicit Probe(const sim::Session& s) : session(s) {}
  const sim::Session& session;
  long frames = 0, probe_fail = 0, real_fail = 0, both = 0;
  long rejected_before = 0;
  bool failed_now = false;
  core::DriverInput last{};
  std::map<std::string, long> top;  // state with the largest weighted error, failing first tries
  // Failing first tries / frames, by bin.
  std::map<std::string, std::pair<long, long>> by_speed, by_slip, by_change;
  std::vector<double> h_fail, h_pass, hl_fail, hl_pass;

  static std::string speed_bin(double v) {
    if (v < 1) return "a) < 1 m/s";
    if (v < 5) return "b) 1–5 m/s";
    if (v < 10) return "c) 5–10 m/s";
    if (v < 15) return "d) 10–15 m/s";
    return "e) >= 15 m/s";
  }
  static std::string slip_bin(double s) {
    if (s < 0.01) return "a) < 0.01";
    if (s < 0.03) return "b) 0.01–0.03";
    if (s < 0.1) return "c) 0.03–0.1";
    return "d) >= 0.1";
  }
  static std::string change_bin(double dh) {
    if (dh == 0) return "a) none";
    if (dh < 0.001) return "b) < 0.001";
    if (dh < 0.01) return "c) 0.001–0.01";
    return "d) >= 0.01";
  }

  void on_frame_start(const sim::FrameStart& fs) override {
    const core::Simulator& sim = session.simulator();
    const core::StepProbe p = sim.probe_first_step();
    failed_now = p.error_norm > 1.0;
    const core::Outputs& out = fs.outputs();
    double slip = 0;
    for (int i = 0; i < sim.model().layout().n_wheels; ++i)
      slip = std::max(slip, std::fabs(out.wheel[i].slip_x));
    const double dh = std::fabs(fs.input->motor_command - last.motor_command) +
                      std::fabs(fs.input->brake - last.brake);
    last = *fs.input;
    auto count = [&](std::pair<long, long>& c) {
      c.second++;
      if (failed_now) c.first++;
    };
    count(by_speed[speed_bin(std::fabs(fs.state.vx_mps()))]);
    count(by_slip[slip_bin(slip)]);
    count(by_change[change_bin(dh)]);
    // h·λ of the stiffest wheel-spin mode: λ = ∂ω̇_i/∂ω_i by a central difference.
    {
      const core::StateLayout& l = sim.model().layout();
      std::vector<double> y(sim.state()), d1(y.size()), d2(y.size());
      double lam = 0.0;
      for (int i = 0; i < l.n_wheels; ++i) {
        const double w = y[l.wheels + i], dw = 1e-4 * std::max(1.0, std::fabs(w));
        y[l.wheels + i] = w + dw;
        sim.model().derivatives(sim.frame_inputs(), y.data(), d1.data(), nullptr);
        y[l.wheels + i] = w - dw;
        sim.model().derivatives(sim.frame_inputs(), y.data(), d2.data(), nullptr);
        y[l.wheels + i] = w;
        lam = std::min(lam, (d1[l.wheels + i] - d2[l.wheels + i]) / (2 * dw));
      }
      (failed_now ? hl_fail : hl_pass).push_back(p.h_s * lam);
    }
    if (failed_now) {
      ++probe_fail;
      const auto it = std::max_element(p.weighted_error.begin(), p.weighted_error.end());
      ++top[state_name(sim.model().layout(), static_cast<int>(it - p.weighted_error.begin()))];
      h_fail.push_back(p.h_s);
    } else {
      h_pass.push_back(p.h_s);
    }
    rejected_before = sim.stats().rejected_steps;
  }
  void on_frame_end(const sim::FrameEnd&) override {
    ++frames;
    const bool real = session.simulator().stats().rejected_steps > rejected_before;
    real_fail += real;
    both += real && failed_now;
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void table(const char* what, const std::map<std::string, std::pair<long, long>>& m) {
  fmt::print("\n| {} | frames | first try fails |\n|---|---|---|\n", what);
  for (const auto& [k, c] : m)
    fmt::print("| {} | {} | {:.1f} % |\n", k.substr(3), c.second,
               c.second ? 100.0 * static_cast<double>(c.first) / static_cast<double>(c.second) : 0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 ? argv[1] : std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml";
  const auto seed = static_cast<std::uint64_t>(argc > 2 ? std::stoul(argv[2]) : 1);
  std::vector<std::pair<std::string, std::string>> set{{"output.rate_hz", "0"}};
  for (int i = 3; i < argc; ++i) {  // KEY=VALUE overrides, as iwdsim run --set takes them
    const std::string kv = argv[i];
    const auto eq = kv.find('=');
    if (eq != std::string::npos) set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  const io::Scenario s = io::load_scenario(file, set, seed);
  sim::HandlingMaps maps;
  sim::Session session(s, maps);
  Probe probe(session);
  session.add_observer(probe);
  while (!session.done()) session.step();
  const core::SolverStats st = session.simulator().stats();
  fmt::print("# {} (seed {})\n\n", file, seed);
  fmt::print(
      "| frames | steps per frame | rejected per accepted step | frames with a rejection | first "
      "try fails "
      "(replayed) | both |\n|---|---|---|---|---|---|\n");
  fmt::print("| {} | {:.3f} | {:.1f} % | {} | {} | {} |\n", probe.frames,
             static_cast<double>(st.steps) / static_cast<double>(st.frames),
             100.0 * static_cast<double>(st.rejected_steps) / static_cast<double>(st.steps),
             probe.real_fail, probe.probe_fail, probe.both);
  fmt::print("\nFirst step tried: median {:.2f} ms where it fails, {:.2f} ms where it passes.\n",
             1e3 * median(probe.h_fail), 1e3 * median(probe.h_pass));
  fmt::print(
      "h·λ of the stiffest wheel-spin mode (λ = ∂ω̇/∂ω): median {:.2f} where the first try "
      "fails, {:.2f} where it passes.\n",
      median(probe.hl_fail), median(probe.hl_pass));
  fmt::print(
      "\n| state with the largest weighted error, failing first tries | count |\n|---|---|\n");
  std::vector<std::pair<long, std::string>> tops;
  for (const auto& [k, c] : probe.top) tops.emplace_back(c, k);
  std::sort(tops.rbegin(), tops.rend());
  for (const auto& [c, k] : tops) fmt::print("| {} | {} |\n", k, c);
  table("speed at the frame start", probe.by_speed);
  table("largest longitudinal slip", probe.by_slip);
  table("change of h and brake at the frame start", probe.by_change);
  return 0;
}
