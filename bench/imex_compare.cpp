// IMEX against explicit Fehlberg (docs/performance.md §7): the 200 s open-loop manoeuvre
// (bench/scenarios/openloop-200s.yaml) and the paper scenario, seed 1, each by RKF45 and by the
// IMEX pairs of ARKODE ARKStep (core::SolverSettings::Method), in-process, one thread, no
// recording, the methods' runs interleaved so that all see the same machine load. Prints, as
// Markdown, per run and method: steps, rejected steps, right-hand sides (fe and fi) per frame,
// Newton iterations and linear solves per step, the run loop's realtime factor (median and range
// of RUNS; summary.json solver.realtime_factor), and the answers against RKF45's.
//   build/release/bench/imex_compare [RUNS] [openloop|paper|both] [METHOD...]
// METHOD: rkf45, ark324, ark437, ark548; default RUNS 3, both, all four.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/scenario.hpp"
#include "sim/session.hpp"

using namespace iwdsim;
using Method = core::SolverSettings::Method;

namespace {

const std::map<std::string, Method> kMethods = {{"rkf45", Method::kRkf45},
                                                {"ark324", Method::kImexArk324},
                                                {"ark437", Method::kImexArk437},
                                                {"ark548", Method::kImexArk548}};

struct Outcome {
  core::SolverStats st;
  double avg_kmh = 0, max_outlet_c = 0, balance = 0;
  double vx = 0, vy = 0, x = 0, y = 0, yaw = 0, s = 0;
  std::vector<double> rtf;  // run loop realtime factor of every run
};

Outcome run_once(const io::Scenario& base, Method m, sim::HandlingMaps& maps) {
  io::Scenario s = base;
  s.solver.method = m;
  sim::Session session(s, maps);
  while (!session.done()) session.step();
  const core::StateView v = session.state();
  Outcome o;
  o.vx = v.vx_mps();
  o.vy = v.vy_mps();
  o.x = v.x_m();
  o.y = v.y_m();
  o.yaw = v.yaw_rad();
  o.s = v.distance_m();
  const sim::RunResult r = session.finish();
  o.st = r.solver;
  o.avg_kmh = 3.6 * r.average_speed_mps();
  o.max_outlet_c = r.duty.cooling.max_motor_outlet_c;
  o.balance = r.energy.relative_error;
  o.rtf.push_back(r.solver.realtime_factor());
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string rel(double a, double ref) {
  return fmt::format("{:+.4f} %", ref != 0 ? 100.0 * (a - ref) / std::fabs(ref) : 0.0);
}

void compare(const char* name, const io::Scenario& s, int runs,
             const std::vector<std::string>& methods) {
  std::map<std::string, Outcome> res;
  sim::HandlingMaps maps;  // one measurement for every run and method
  for (int k = 0; k < runs; ++k)
    for (const std::string& m : methods) {
      Outcome o = run_once(s, kMethods.at(m), maps);
      auto it = res.find(m);
      if (it == res.end())
        res.emplace(m, o);
      else
        it->second.rtf.push_back(o.rtf.front());
    }
  fmt::print("\n## {}\n\n", name);
  fmt::print(
      "| method | steps per frame | rejected per step | fe per frame | fi per frame | Newton "
      "iterations per step | linear solves per step | Jacobians | Newton failures | run loop × "
      "real time, median (range) of {} |\n|---|---|---|---|---|---|---|---|---|---|\n",
      runs);
  for (const std::string& m : methods) {
    const Outcome& o = res.at(m);
    const auto fr = static_cast<double>(o.st.frames), st = static_cast<double>(o.st.steps);
    fmt::print(
        "| {} | {:.3f} | {:.1f} % | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {} | {} | {:.0f} "
        "({:.0f}–{:.0f}) |\n",
        m, st / fr, 100.0 * static_cast<double>(o.st.rejected_steps) / st,
        static_cast<double>(o.st.rhs_evals) / fr, static_cast<double>(o.st.rhs_evals_implicit) / fr,
        static_cast<double>(o.st.newton_iters) / st, static_cast<double>(o.st.linear_solves) / st,
        o.st.jac_evals, o.st.newton_fails, median(o.rtf),
        *std::min_element(o.rtf.begin(), o.rtf.end()),
        *std::max_element(o.rtf.begin(), o.rtf.end()));
  }
  const Outcome& ref = res.at(methods.front());
  fmt::print(
      "\n| method | mean speed [km/h] | peak motor outlet [°C] | final vx [m/s] | final x [m] | "
      "final y [m] | final yaw [rad] | final s [m] | energy balance error |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& m : methods) {
    const Outcome& o = res.at(m);
    fmt::print(
        "| {} | {:.4f} ({}) | {:.4f} ({}) | {:.5f} ({}) | {:.3f} ({}) | {:.3f} ({}) | "
        "{:.5f} ({}) | {:.3f} ({}) | {:.2e} |\n",
        m, o.avg_kmh, rel(o.avg_kmh, ref.avg_kmh), o.max_outlet_c,
        rel(o.max_outlet_c, ref.max_outlet_c), o.vx, rel(o.vx, ref.vx), o.x, rel(o.x, ref.x), o.y,
        rel(o.y, ref.y), o.yaw, rel(o.yaw, ref.yaw), o.s, rel(o.s, ref.s), o.balance);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 3;
  const std::string which = argc > 2 ? argv[2] : "both";
  std::vector<std::string> methods;
  for (int i = 3; i < argc; ++i) {
    if (!kMethods.count(argv[i])) throw std::invalid_argument(std::string("method? ") + argv[i]);
    methods.emplace_back(argv[i]);
  }
  if (methods.empty()) methods = {"rkf45", "ark324", "ark437", "ark548"};
  const std::string src = IWDSIM_SOURCE_DIR;
  if (which == "both" || which == "openloop")
    compare("open-loop manoeuvre, 200 s (bench/scenarios/openloop-200s.yaml)",
            io::load_scenario(src + "/bench/scenarios/openloop-200s.yaml", {}, 1), runs, methods);
  if (which == "both" || which == "paper")
    compare("paper scenario, seed 1 (scenarios/paper-8x8-soil.yaml, output.rate_hz 0)",
            io::load_scenario(src + "/scenarios/paper-8x8-soil.yaml", {{"output.rate_hz", "0"}}, 1),
            runs, methods);
  return 0;
}
