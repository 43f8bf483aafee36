// libFuzzer target of a campaign's job records, rows/NNNNNNN.json (docs/fuzzing.md): every input
// is parsed as a record's text (io::parse_json_text, as the file reader and the MPI root do) and
// checked by campaign::from_record, the one reader of records. An accepted record is written
// back (campaign::to_record) and read again, which must give the same record, and its figures
// are summarised as campaign.json summarises them (campaign::summary_json).
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings (a record that
// does not read back as written aborts); the io::InputError of a damaged or foreign record is
// normal (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "fuzz_common.hpp"
#include "io/json_file.hpp"

namespace {

using namespace iwdsim;

const io::JsonSource kSource{"campaign/rows/0000000.json",
                             "a job record written by iwdsim campaign",
                             "remove it to run the job again"};

void read_record(const std::string& text) {
  const campaign::JobResult r = campaign::from_record(io::parse_json_text(text, kSource).root());
  const nlohmann::json written = campaign::to_record(r);
  const campaign::JobResult back =
      campaign::from_record(io::parse_json_text(written.dump(), kSource).root());
  if (campaign::to_record(back) != written) std::abort();  // a record must read back as written
  (void)campaign::summary_json(r.figures).dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] { read_record(text); });
  return 0;
}
