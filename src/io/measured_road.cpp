// Measured roads: dispatch on the extension (docs/routes.md "Fitting road statistics").
#include "io/measured_road.hpp"

#include <algorithm>
#include <cctype>
#include <pugixml.hpp>
#include <string>

#include "io/gps_track.hpp"
#include "io/opendrive_file.hpp"
#include "io/route_csv.hpp"

namespace iwdsim::io {
namespace {

// Every road of an OpenDRIVE file outside junctions, each on its reference line.
std::vector<std::shared_ptr<const core::TableRoute>> opendrive_roads(
    const std::filesystem::path& file, Diagnostics& diag) {
  std::vector<std::shared_ptr<const core::TableRoute>> out;
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) {
    // read_opendrive locates the parse error at its line.
    OpenDriveRequest req{file, file.string(), file.string(), {"?"}, 0, 0.8, 0.015};
    read_opendrive(req, {file.string(), "", 0}, diag);
    return out;
  }
  for (const pugi::xml_node road : doc.child("OpenDRIVE").children("road")) {
    const std::string junction = road.attribute("junction").as_string("-1");
    if (junction != "-1" && !junction.empty()) continue;
    OpenDriveRequest req{file, file.string(), file.string(), {road.attribute("id").as_string()},
                         0,    0.8,           0.015};
    if (auto od = read_opendrive(req, {file.string(), "", 0}, diag))
      out.push_back(std::make_shared<core::TableRoute>(od->route->table()));
  }
  if (out.empty() && diag.empty())
    diag.add({file.string(), "", 0, "no road outside a junction", "an OpenDRIVE file with roads"});
  return out;
}

}  // namespace

std::vector<std::shared_ptr<const core::TableRoute>> load_measured_roads(
    const std::filesystem::path& file, Diagnostics& diag) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".csv") {
    std::shared_ptr<const core::TableRoute> r = read_route_csv(file, diag);
    if (r) return {r};
    return {};
  }
  if (ext == ".gpx") {
    GpsRoute g = import_gps_route(file, road::SmoothingParams{}, 0.8, 0.015, diag);
    if (g.route) return {g.route};
    return {};
  }
  if (ext == ".xodr") return opendrive_roads(file, diag);
  diag.add({file.string(), "", 0,
            ext.empty() ? "a file without extension" : "a file of extension '" + ext + "'",
            "a measured road: an iwdsim route CSV (.csv), a GPS track (.gpx) or an OpenDRIVE "
            "file (.xodr)"});
  return {};
}

}  // namespace iwdsim::io
