// The names of a scenario's modes as its file writes them (docs/interface.md "Scenario files").
#include "sim/scenario.hpp"

namespace iwdsim::sim {

const std::vector<std::string>& driver_kind_names() {
  static const std::vector<std::string> names = {"auto", "open_loop", "replay", "human", "trace"};
  return names;
}

const char* driver_kind_name(DriverKind k) {
  return driver_kind_names()[static_cast<std::size_t>(k)].c_str();
}

std::optional<DriverKind> driver_kind_named(std::string_view name) {
  const auto& names = driver_kind_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<DriverKind>(i);
  return std::nullopt;
}

}  // namespace iwdsim::sim
