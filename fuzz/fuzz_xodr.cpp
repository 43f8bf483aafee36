// libFuzzer target of the OpenDRIVE reader (docs/fuzzing.md): every input is read as an
// OpenDRIVE file from memory (io::read_opendrive_text, the reader of the file's text) for a few
// requests: road "1" on its lane -1 and on the reference line, and the chain of roads "1", "2";
// then the accepted route is sampled and its lane widths asked.
// Only crashes, sanitizer reports, leaks, timeouts and out-of-memory are findings; the reader's
// documented exceptions for bad input are normal (fuzz_common.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "io/opendrive_file.hpp"

namespace {

using namespace iwdsim;

void as_route(const std::string& text, std::vector<std::string> roads, int lane) {
  io::OpenDriveRequest req;
  req.shown = "fuzz.xodr";
  req.roads = std::move(roads);
  req.lane = lane;
  io::Diagnostics diag;
  const auto r = io::read_opendrive_text(text, req, {"fuzz.yaml", "route.opendrive.road", 1}, diag);
  (void)diag.to_string();
  if (!r) return;
  const double len = r->route->length_m();
  for (double s : {-1.0, 0.0, 0.25, len / 3, len / 2, len, len + 1.0}) {
    (void)r->route->at(s);
    (void)r->route->widths().lane_width_at(s);
    (void)r->route->widths().road_width_at(s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::guarded([&] { as_route(text, {"1"}, -1); });
  fuzz::guarded([&] { as_route(text, {"1"}, 0); });
  fuzz::guarded([&] { as_route(text, {"1", "2"}, -1); });
  return 0;
}
