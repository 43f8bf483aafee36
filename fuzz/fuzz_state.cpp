// libFuzzer target of a campaign folder's campaign-state.json (docs/fuzzing.md): every input is
// read as the state's text (campaign::state_from_text: io::parse_json_text, then the checks of
// campaign::read_state) and as the file itself (campaign::read_state on a scratch folder: the
// regular-file and size checks of campaign/own_files.hpp too); an accepted state's shard is then
// asked which jobs it owns, as a resume and a merge do.
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the
// io::InputError of a damaged or foreign state is normal (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "campaign/campaign.hpp"
#include "fuzz_common.hpp"

namespace {

using namespace iwdsim;

void use(const campaign::CampaignState& s) {
  if (!s.shard) return;
  std::size_t owned = 0;
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, s.jobs, s.jobs + 1})
    owned += s.shard->owns(k) ? 1 : 0;
  (void)owned;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path dir = [] {
    const auto d = fuzz::scratch() / "campaign";
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] { use(campaign::state_from_text(text, "campaign/campaign-state.json")); });
  fuzz::write_scratch("campaign/campaign-state.json", text);
  fuzz::guarded([&] { use(campaign::read_state(dir)); });
  return 0;
}
