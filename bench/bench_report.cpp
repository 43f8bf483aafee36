// Speed of the run report (docs/report.md §3): report.html built from the 100 km synthetic run
// of the report tests (a 10 Hz time series), read, decimated and written. The size of the file
// is a counter; the browser's opening time is printed by tests/report/browser_check.cjs when the
// browser test runs (ReportBrowser.HundredKmReportIsSmallAndOpens), which asserts no time.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "report/report.hpp"
#include "synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& hundred_km_run() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / "iwdsim-bench-report-100km";
    fs::remove_all(d);
    // As the browser test makes it: 100 km, 20 ms frames, 10 Hz time series, seed 2.
    iwdsim::testing::write_synthetic_run(d, {100000.0, 0.02, 10.0, 2});
    return d;
  }();
  return dir;
}

void BM_BuildReport100km(benchmark::State& state) {
  const fs::path& dir = hundred_km_run();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string html = iwdsim::report::build_report(dir);
    bytes = html.size();
    benchmark::DoNotOptimize(html.data());
  }
  state.counters["report_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["timeseries_MB"] =
      static_cast<double>(fs::file_size(dir / "timeseries.csv")) / 1e6;
}
BENCHMARK(BM_BuildReport100km)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
