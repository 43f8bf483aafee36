// Input diagnostics: one line per problem, naming file, key path, line, found and allowed
// (docs/interface.md, errors).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace iwdsim::io {

/// One problem found in an input file.
struct Diagnostic {
  std::string file;      ///< file as the user named it ("--set" for command-line overrides)
  std::string key_path;  ///< dotted key path, e.g. "vehicle.mass_kg" ("" for the whole file)
  int line = 0;          ///< 1-based line, 0 when unknown
  std::string found;     ///< what was found
  std::string allowed;   ///< what is allowed
  int column = 0;        ///< 1-based column of `line`, 0 when unknown (told only with a line)
  /// "error: FILE:LINE: KEY: found FOUND; allowed ALLOWED" ("FILE:LINE:COLUMN:" with a column)
  std::string to_string() const;
};

/// Collects problems so that a user sees all of them at once, not one per run.
class Diagnostics {
 public:
  /// Records a problem. One whose key path a `--set` override gave (the path or below it; or a
  /// key the override created, which has no line) is told as that option's: file
  /// "--set KEY=VALUE", no line.
  void add(Diagnostic d);
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  /// All problems, one per line.
  std::string to_string() const;
  /// Throws InputError if any problem was recorded.
  void throw_if_any() const;

  /// Remembers the override `--set path=value` (path dotted, list items by number: axles.1.x).
  void note_override(const std::string& path, const std::string& value);

 private:
  std::vector<Diagnostic> items_;
  std::vector<std::pair<std::string, std::string>> overrides_;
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
