// libFuzzer target of a run folder's manifest.json (docs/fuzzing.md): every input is read by the
// three readers of a manifest: what a run checks before it replaces a folder (io::manifest_refusal
// of the parsed text, for a folder holding a run's usual files), what `iwdsim report` checks
// (io::verify_manifest on a scratch folder holding the input as manifest.json beside a
// summary.json) and what `iwdsim size` checks (campaign::check_sizing_dir on that folder).
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the
// io::InputError of a damaged or foreign manifest is normal, and so is the std::runtime_error of
// a file the manifest lists that cannot be read (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/sizing.hpp"
#include "fuzz_common.hpp"
#include "io/json_file.hpp"
#include "io/result_dir.hpp"

namespace {

using namespace iwdsim;

const std::vector<std::string> kNames = {"manifest.json", "report.html",  "requirements.csv",
                                         "route.csv",     "summary.json", "timeseries.csv"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    const auto d = fuzz::scratch() / "run";
    std::filesystem::create_directories(d);
    fuzz::write_scratch("run/summary.json", "{\"distance_m\": 1}\n");
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] {
    (void)io::manifest_refusal(
        io::parse_json_text(text, {"run/manifest.json", "a manifest.json written by iwdsim", ""}),
        kNames);
  });
  fuzz::write_scratch("run/manifest.json", text);
  fuzz::guarded([&] { (void)io::verify_manifest(dir, "report.html"); });
  fuzz::guarded([&] { campaign::check_sizing_dir(dir); });
  return 0;
}
