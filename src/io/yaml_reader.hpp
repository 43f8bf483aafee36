// Validated reading of YAML mappings: every problem becomes a Diagnostic (docs/interface.md),
// unknown keys are reported, numbers are range-checked. All file formats of iwdsim read through
// this; the fields of a definition struct through its parameter table (read_fields).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/param_table.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Allowed interval of a number: the parameter tables' own (core/param_table.hpp).
using core::Range;

/// A YAML document read from a file (or a string, for tests).
struct YamlFile {
  YAML::Node root;
  std::string name;           ///< file name as shown in diagnostics
  std::filesystem::path dir;  ///< directory that relative paths in the file are resolved against
};

/// Loads a YAML file; a missing file or malformed YAML is recorded in `diag` and gives a null root.
YamlFile load_yaml_file(const std::filesystem::path& path, Diagnostics& diag);
/// Parses YAML text; `name` is used in diagnostics.
YamlFile load_yaml_string(const std::string& text, const std::string& name, Diagnostics& diag,
                          std::filesystem::path dir = {});

/// Applies `key.path=value` overrides whose path starts with `prefix` (e.g. "vehicle.") to `root`.
/// The value is parsed as a YAML scalar or flow sequence. Path segments that are integers index
/// sequences. Problems (a path through a scalar) are recorded in `diag` with file "--set".
void apply_overrides(YAML::Node& root, const std::string& prefix,
                     const std::vector<std::pair<std::string, std::string>>& overrides,
                     Diagnostics& diag);

/// Reads one mapping; remembers which keys were read so that finish() reports unknown ones.
class MapReader {
 public:
  MapReader(YAML::Node node, std::string file, std::string path, Diagnostics& diag);

  bool valid() const { return valid_; }  ///< the node is a mapping
  bool has(const std::string& key) const;
  /// Number in `range`; if absent, `def` (or a "missing key" problem when `def` is empty).
  double number(const std::string& key, Range range, std::optional<double> def = std::nullopt);
  int integer(const std::string& key, int min, int max, std::optional<int> def = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> def = std::nullopt);
  /// String; if `choices` is non-empty the value must be one of them.
  std::string string(const std::string& key, std::optional<std::string> def = std::nullopt,
                     const std::vector<std::string>& choices = {});
  /// Sequence of numbers, each in `range`; size within [min_size, max_size].
  std::vector<double> numbers(const std::string& key, Range range, std::size_t min_size,
                              std::size_t max_size, std::optional<std::vector<double>> def = {});
  /// Table of rows of numbers, e.g. [[t_s, value], ...]; each row exactly `columns` long.
  std::vector<std::vector<double>> table(const std::string& key, std::size_t columns,
                                         std::size_t min_rows, bool required);
  /// A nested mapping (an empty, valid reader when absent and not required).
  MapReader map(const std::string& key, bool required = false);
  /// The raw node (marks the key as read); null when absent.
  YAML::Node node(const std::string& key);
  /// Marks a key as read without interpreting it.
  void accept(const std::string& key) { read_.insert(key); }

  /// Records a problem with key `key` of this mapping.
  void problem(const std::string& key, const std::string& found, const std::string& allowed);
  /// Reports every key that was not read as unknown.
  void finish();

  std::string key_path(const std::string& key) const;
  int line_of(const std::string& key) const;
  /// Line of a key path below this mapping, e.g. "axles[1].x_from_rear_m"; where the path leaves
  /// the document, the line of its last key that is there.
  int line_of_path(const std::string& path) const;
  int line() const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  Diagnostics& diagnostics() { return *diag_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  Diagnostics* diag_;
  bool valid_ = false;
  std::set<std::string> read_;
};

/// Describes a YAML node for a "found ..." message, e.g. "'abc' (text)" or "a list".
std::string describe_node(const YAML::Node& n);

/// Reads the keys of `table` from `m` into `def`: a number in the table's range (file units,
/// stored as SI), a whole number, or a flag. An absent key leaves the field as it is (the
/// struct's default, or a preset's), or is a "missing key" problem when the table requires it.
/// Lists are left to the caller (who takes their ranges from the table).
template <class Def>
void read_fields(MapReader& m, const core::ParamTable<Def>& table, Def& def) {
  for (const core::Param<Def>& p : table) {
    if (p.when && !p.when(def)) continue;
    if (std::holds_alternative<std::vector<double> Def::*>(p.member)) continue;
    if (!p.required && !m.has(p.key)) {
      m.accept(p.key);
      continue;
    }
    if (auto* num = std::get_if<double Def::*>(&p.member)) {
      const double x = m.number(p.key, p.range);
      if (!std::isnan(x) || p.required) def.*(*num) = p.scale.to_si(x);
    } else if (auto* whole = std::get_if<int Def::*>(&p.member)) {
      const int lo = static_cast<int>(p.range.min), hi = static_cast<int>(p.range.max);
      def.*(*whole) =
          p.required ? m.integer(p.key, lo, hi) : m.integer(p.key, lo, hi, def.*(*whole));
    } else if (auto* wide = std::get_if<long Def::*>(&p.member)) {
      const int lo = static_cast<int>(p.range.min), hi = static_cast<int>(p.range.max);
      def.*(*wide) = p.required ? m.integer(p.key, lo, hi)
                                : m.integer(p.key, lo, hi, static_cast<int>(def.*(*wide)));
    } else if (auto* flag = std::get_if<bool Def::*>(&p.member)) {
      def.*(*flag) = p.required ? m.boolean(p.key) : m.boolean(p.key, def.*(*flag));
    }
  }
}

}  // namespace iwdsim::io
