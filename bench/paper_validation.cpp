// The paper's experiment over seeds 1–10 for each driver qualification (docs/validation.md),
// run in-process (one session per seed, no files): mean and spread of the average speed and of the
// peak motor-outlet coolant temperature, beside the paper's 34.7 km/h and <= 65 °C. Prints a
// Markdown table.
//   build/release/bench/paper_validation [scenario] [seeds] [qualifications, comma-separated]
// Default qualifications: novice, average and expert.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/scenario.hpp"
#include "sim/session.hpp"

using namespace iwdsim;

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 ? argv[1] : std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml";
  const int seeds = argc > 2 ? std::stoi(argv[2]) : 10;
  std::vector<std::string> quals;
  {
    const std::string list = argc > 3 ? argv[3] : "novice,average,expert";
    std::size_t a = 0;
    while (a <= list.size()) {
      const std::size_t b = std::min(list.find(',', a), list.size());
      quals.push_back(list.substr(a, b - a));
      a = b + 1;
    }
  }
  fmt::print(
      "| driver | average speed km/h: mean ± sd (min–max) | peak motor outlet °C: mean ± sd "
      "(min–max) | energy kWh/km | wall s per run |\n|---|---|---|---|---|\n");
  sim::HandlingMaps maps;  // one measurement for every run
  for (const std::string& q : quals) {
    std::vector<double> v, t, e;
    double wall = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const io::Scenario s =
          io::load_scenario(file, {{"driver.qualification", q}, {"output.rate_hz", "0"}},
                            static_cast<std::uint64_t>(seed));
      sim::Session session(s, maps);
      while (!session.done()) session.step();
      const sim::RunResult r = session.finish();
      v.push_back(core::mps_to_kmh(r.average_speed_mps()));
      t.push_back(r.duty.cooling.max_motor_outlet_c);
      e.push_back(r.kwh_per_km());
      wall += r.solver.wall_s;
    }
    auto stats = [](const std::vector<double>& x) {
      double m = 0, sd = 0, lo = 1e300, hi = -1e300;
      for (double a : x) {
        m += a;
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
      m /= static_cast<double>(x.size());
      for (double a : x) sd += (a - m) * (a - m);
      sd = std::sqrt(sd / static_cast<double>(x.size() > 1 ? x.size() - 1 : 1));
      return fmt::format("{:.2f} ± {:.2f} ({:.2f}–{:.2f})", m, sd, lo, hi);
    };
    double em = 0;
    for (double a : e) em += a / static_cast<double>(e.size());
    fmt::print("| {} | {} | {} | {:.2f} | {:.2f} |\n", q, stats(v), stats(t), em,
               wall / static_cast<double>(seeds));
  }
  return 0;
}
