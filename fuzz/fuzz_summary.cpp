// libFuzzer target of a run folder's summary.json (docs/fuzzing.md): every input is written as
// summary.json into a scratch run folder (without timeseries.csv and route.csv) and read by its
// one reader, `iwdsim report`'s report::build_report, which draws the report from it.
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the
// io::InputError of a damaged or foreign summary is normal (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_common.hpp"
#include "report/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace iwdsim;
  static const std::filesystem::path dir = [] {
    const auto d = fuzz::scratch() / "run";
    std::filesystem::create_directories(d);
    return d;
  }();
  fuzz::write_scratch("run/summary.json", std::string(reinterpret_cast<const char*>(data), size));
  fuzz::guarded([&] { (void)report::build_report(dir); });
  return 0;
}
