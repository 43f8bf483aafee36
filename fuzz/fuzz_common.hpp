// Shared parts of the loaders' fuzz targets (docs/fuzzing.md): a per-process scratch folder for
// loaders that read only files, and the rule of what counts as a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/diagnostics.hpp"

namespace iwdsim::fuzz {

/// /tmp/iwdsim-fuzz-PID: `scenarios/` for the inputs written as files, and the repository's
/// `vehicles/`, `roads/`, `inputs/` linked beside it (read only), so that the relative paths of a
/// shipped scenario (`../vehicles/paper-8x8.yaml`) resolve as they do in the source tree.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("iwdsim-fuzz-" + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(d, ec);  // a folder left by an earlier process of the same pid
    fs::create_directories(d / "scenarios");
    for (const char* sub : {"vehicles", "roads", "inputs"})
      fs::create_directory_symlink(fs::path(IWDSIM_SOURCE_DIR) / sub, d / sub, ec);
    // Removes the links, not what they point to (remove_all does not follow symbolic links).
    std::atexit([] {
      std::error_code e;
      fs::remove_all(fs::temp_directory_path() / ("iwdsim-fuzz-" + std::to_string(::getpid())), e);
    });
    return d;
  }();
  return dir;
}

/// Writes `text` to `scratch()/rel` (truncating) and returns the path.
inline std::filesystem::path write_scratch(const std::string& rel, const std::string& text) {
  const std::filesystem::path p = scratch() / rel;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  return p;
}

/// IWDSIM_FUZZ_STRICT=1: only io::InputError (the diagnostics of docs/interface.md) is normal; any
/// other exception escaping a loader aborts, so it is kept as a finding. Off by default: then
/// std::invalid_argument and std::runtime_error are normal as well.
inline bool strict() {
  static const bool s = [] {
    const char* e = std::getenv("IWDSIM_FUZZ_STRICT");
    return e != nullptr && *e != '\0' && *e != '0';
  }();
  return s;
}

/// Runs one loader on one input. The exceptions that bad input is documented to give are normal;
/// any other (std::out_of_range, std::length_error, std::bad_alloc, YAML::Exception in strict
/// mode, ...) escapes to libFuzzer, which reports it as a crash and saves the input. Crashes,
/// sanitizer reports, leaks, timeouts and running out of memory are the findings.
template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    (void)e.diagnostics().to_string();  // every problem line is formatted, as the command does
  } catch (const std::invalid_argument&) {
    if (strict()) throw;
  } catch (const std::runtime_error&) {
    if (strict()) throw;
  }
}

}  // namespace iwdsim::fuzz
