// Input diagnostics: one line per problem, naming file, key path, line, found and allowed
// (docs/interface.md, errors).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace iwdsim::io {

/// One problem found in an input file.
struct Diagnostic {
  std::string file;      ///< file as the user named it ("--set" for command-line overrides)
  std::string key_path;  ///< dotted key path, e.g. "vehicle.mass_kg" ("" for the whole file)
  int line = 0;          ///< 1-based line, 0 when unknown
  std::string found;     ///< what was found
  std::string allowed;   ///< what is allowed
  /// "error: FILE:LINE: KEY: found FOUND; allowed ALLOWED"
  std::string to_string() const;
};

/// Collects problems so that a user sees all of them at once, not one per run.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// All problems, one per line.
  std::string to_string() const;
  /// Throws InputError if any problem was recorded.
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown when an input file is wrong; the command line turns it into exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics d);
  const Diagnostics& diagnostics() const { return diag_; }

 private:
  Diagnostics diag_;
};

}  // namespace iwdsim::io
