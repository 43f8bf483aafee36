// Input diagnostics (docs/interface.md error lines).
#include "io/diagnostics.hpp"

namespace iwdsim::io {

std::string Diagnostic::to_string() const {
  std::string s = "error: " + file;
  if (line > 0) s += ":" + std::to_string(line);
  if (line > 0 && column > 0) s += ":" + std::to_string(column);
  s += ": ";
  if (!key_path.empty()) s += key_path + ": ";
  s += "found " + found;
  if (!allowed.empty()) s += "; allowed " + allowed;
  return s;
}

namespace {

// "axles[1].x" -> "axles.1.x": key paths as --set spells them.
std::string dotted(const std::string& key_path) {
  std::string s;
  for (char c : key_path) {
    if (c == '[')
      s += '.';
    else if (c != ']')
      s += c;
  }
  return s;
}

// Whether `a` is `b` or a key path below it.
bool at_or_below(const std::string& a, const std::string& b) {
  return a.size() >= b.size() && a.compare(0, b.size(), b) == 0 &&
         (a.size() == b.size() || a[b.size()] == '.');
}

}  // namespace

void Diagnostics::note_override(const std::string& path, const std::string& value) {
  for (auto& o : overrides_)
    if (o.first == path) {
      o.second = value;  // the last --set of a key wins, as it does in the tree
      return;
    }
  overrides_.emplace_back(path, value);
}

void Diagnostics::add(Diagnostic d) {
  if (!d.key_path.empty() && d.file.rfind("--set", 0) != 0) {
    const std::string k = dotted(d.key_path);
    for (const auto& [path, value] : overrides_) {
      if (!(at_or_below(k, path) || (d.line == 0 && at_or_below(path, k)))) continue;
      d.file = "--set " + path + "=" + value;
      d.line = 0;
      d.column = 0;
      if (k == path) d.key_path.clear();
      break;
    }
  }
  items_.push_back(std::move(d));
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
