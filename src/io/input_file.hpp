// The limits every input file is held to before it is parsed (docs/interface.md, "Errors"):
// iwdsim reads regular files only (no folder, device, fifo or socket), of a bounded size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// YAML files (scenario, vehicle, road, input map): at most 4 MiB, 200 000 nodes (aliases
/// counted as the nodes they stand for), nested at most 64 deep.
inline constexpr std::uintmax_t kMaxYamlBytes = 4u << 20;
inline constexpr std::size_t kMaxYamlNodes = 200'000;
inline constexpr int kMaxYamlDepth = 64;
/// CSV files (route, replay): streamed, at most 10^7 data rows of at most 1 MiB each.
inline constexpr std::size_t kMaxCsvRows = 10'000'000;
inline constexpr std::size_t kMaxCsvLineBytes = 1u << 20;

/// Why `path` cannot be read as an input file: absent, not a regular file, unreadable, or (when
/// `max_bytes` is given) larger than that. `kind` names what was expected ("YAML file").
/// nullopt when it can be read.
std::optional<Diagnostic> input_file_problem(const std::filesystem::path& path,
                                             const std::string& kind,
                                             std::optional<std::uintmax_t> max_bytes);

/// Reads a whole input file of at most `max_bytes` bytes into `text`; a problem is recorded in
/// `diag` (and false returned).
bool read_input_file(const std::filesystem::path& path, const std::string& kind,
                     std::uintmax_t max_bytes, std::string& text, Diagnostics& diag);

}  // namespace iwdsim::io
