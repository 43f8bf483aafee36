// OpenDRIVE files as routes (docs/routes.md, "Importing OpenDRIVE"; docs/interface.md, route):
// `route: { opendrive: { file: X.xodr, road: ID | roads: [ID, ...], lane: -1, surface | mu, f } }`.
// The file is read with pugixml (every problem at FILE:LINE), the chain of roads is resolved
// through their links and junctions, and the chosen lane's centre is sampled into a table route
// (road/opendrive_geometry). The header's geoReference is checked with PROJ.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/yaml_reader.hpp"
#include "road/opendrive_geometry.hpp"

namespace iwdsim::io {

/// Largest OpenDRIVE file read [bytes] (64 MiB: a city's network).
inline constexpr std::uintmax_t kMaxOpenDriveBytes = 64u << 20;

/// What to take from an OpenDRIVE file.
struct OpenDriveRequest {
  std::filesystem::path file;
  std::string shown;               ///< the file in diagnostics (as resolved)
  std::string named;               ///< the file as the scenario names it (the description)
  std::vector<std::string> roads;  ///< ids of the roads in order (connecting roads optional)
  int lane = -1;                   ///< lane id on the first road, in its direction (0: reference)
  double mu = 0.8, f = 0.015;      ///< surface values given to every sample [-]
};

/// A route read from an OpenDRIVE file.
struct OpenDriveImport {
  std::shared_ptr<const road::LanedRoute> route;
  std::vector<std::string> chain;  ///< the roads driven, connecting roads included
  std::string geo_reference;       ///< the header's PROJ string ("" when none)
  std::string description;         ///< one line for summary.json's `route`
  double mean_lane_width_m = 0.0;  ///< the followed lane's mean width [m] (0 on lane 0)
};

/// Reads `req.file` and samples the chain's lane every core::RoadGrid::kStep_m of road s.
/// Problems of the file are recorded in `diag` at the file's lines; those of the request
/// (a missing road) with `where` (the scenario's key and line); nullopt when any was found.
struct RequestPlace {
  std::string file, key_path;
  int line = 0;
};
std::optional<OpenDriveImport> read_opendrive(const OpenDriveRequest& req,
                                              const RequestPlace& where, Diagnostics& diag);

/// Parses OpenDRIVE text already in memory (`name` in diagnostics) and resolves `req` in it; for
/// the fuzz target and the tests.
std::optional<OpenDriveImport> read_opendrive_text(const std::string& text,
                                                   const OpenDriveRequest& req,
                                                   const RequestPlace& where, Diagnostics& diag);

/// The `route.opendrive` mapping of a scenario: reads its keys, the file (relative to `base`)
/// and the surface preset; problems into the reader's diagnostics.
std::optional<OpenDriveImport> read_opendrive_route(MapReader& m, const std::filesystem::path& base,
                                                    std::string& surface_label);

}  // namespace iwdsim::io
