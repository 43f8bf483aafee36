// Input diagnostics (docs/interface.md error lines).
#include "io/diagnostics.hpp"

namespace iwdsim::io {

std::string Diagnostic::to_string() const {
  std::string s = "error: " + file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key_path.empty()) s += key_path + ": ";
  s += "found " + found;
  if (!allowed.empty()) s += "; allowed " + allowed;
  return s;
}

std::string Diagnostics::to_string() const {
  std::string s;
  for (const auto& d : items_) s += d.to_string() + "\n";
  return s;
}

void Diagnostics::throw_if_any() const {
  if (!items_.empty()) throw InputError(*this);
}

InputError::InputError(Diagnostics d) : std::runtime_error(d.to_string()), diag_(std::move(d)) {}

}  // namespace iwdsim::io
