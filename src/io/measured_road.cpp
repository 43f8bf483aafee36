// Measured roads: dispatch on the extension (docs/routes.md "Fitting road statistics").
#include "io/measured_road.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "io/route_csv.hpp"

namespace iwdsim::io {

std::shared_ptr<const core::TableRoute> load_measured_road(const std::filesystem::path& file,
                                                           Diagnostics& diag) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".csv") return read_route_csv(file, diag);
  diag.add({file.string(), "", 0,
            ext.empty() ? "a file without extension" : "a file of extension '" + ext + "'",
            "a measured road as an iwdsim route CSV (.csv)"});
  return nullptr;
}

}  // namespace iwdsim::io
