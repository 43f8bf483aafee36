// Validated reading of YAML mappings: every problem becomes a Diagnostic (SPEC §8), unknown keys
// are reported, numbers are range-checked. All file formats of iwdsim read through this.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// Allowed interval of a number.
struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open_closed(double a, double b) { return {a, b, true, false}; }
  bool contains(double x) const;
  std::string describe() const;  ///< e.g. "a number > 0", "a number in [0, 1]"
};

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

}  // namespace iwdsim::io
