// Road description files: every statistic of a road type in one YAML file (docs/model.md §6.2),
// read and validated with the error lines of docs/interface.md; presets live in the `roads/`
// folder of the data directory.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/yaml_reader.hpp"
#include "road/road_def.hpp"

namespace iwdsim::io {

/// Reads a road description from a mapping (a road file's root, or an inline `road:` mapping of
/// a scenario). Every problem is recorded in the reader's diagnostics; unknown keys are reported
/// by this function (it calls finish() on every mapping it reads). Keys: see docs/routes.md.
road::RoadDef read_road(MapReader& m);

/// Directory that holds `roads/` (and other data): $IWDSIM_DATA_DIR if set, else the source tree
/// this binary was built from, else the executable's directory and its parents.
std::filesystem::path data_dir();
/// Names of the road presets in data_dir()/roads, sorted.
std::vector<std::string> road_presets();

/// Loads a road: a bare name (no '/' and no ".yaml" suffix) is a preset in data_dir()/roads,
/// anything else a file path, resolved against `base_dir` when relative. Problems (unknown preset
/// — with the list of known ones —, missing file, bad values) are recorded in `diag`; the caller
/// decides when to throw (diag.throw_if_any()).
road::RoadDef load_road(const std::string& preset_or_path, const std::filesystem::path& base_dir,
                        Diagnostics& diag);

/// When `preset_or_path` is a bare name (a preset, as load_road reads it) that names no preset:
/// what is allowed instead (the known presets, or a path), for the caller to report at its own
/// file and line. Empty otherwise.
std::string unknown_road_preset(const std::string& preset_or_path);

}  // namespace iwdsim::io
