// Validated reading of YAML mappings (error lines of docs/interface.md).
#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace iwdsim::io {

namespace {

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  if (r.ec != std::errc() || r.ptr != e) {
    if (s == ".inf" || s == "+.inf") {
      out = INFINITY;
      return true;
    }
    if (s == "-.inf") {
      out = -INFINITY;
      return true;
    }
    return false;
  }
  return true;
}

// The item of sequence `n` that the path segment `part` names ("0", "1", ...), if any: indexing
// a yaml-cpp sequence with a string key would turn it into a mapping.
std::optional<std::size_t> sequence_index(const YAML::Node& n, const std::string& part) {
  if (!n.IsSequence() || part.empty()) return std::nullopt;
  std::size_t i = 0;
  const auto r = std::from_chars(part.data(), part.data() + part.size(), i);
  if (r.ec != std::errc() || r.ptr != part.data() + part.size() || i >= n.size())
    return std::nullopt;
  return i;
}

int mark_line(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const auto m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

}  // namespace

std::string describe_node(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return fmt::format("a list of {} items", n.size());
  if (n.IsMap()) return "a mapping";
  return "an unknown node";
}

YamlFile load_yaml_string(const std::string& text, const std::string& name, Diagnostics& diag,
                          std::filesystem::path dir) {
  YamlFile f;
  f.name = name;
  f.dir = std::move(dir);
  try {
    f.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diag.add({name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML (" + e.msg + ")",
              "YAML 1.2 text"});
    f.root = YAML::Node();
  }
  return f;
}

YamlFile load_yaml_file(const std::filesystem::path& path, Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.add({path.string(), "", 0, "no readable file", "a path to an existing YAML file"});
    YamlFile f;
    f.name = path.string();
    return f;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return load_yaml_string(ss.str(), path.string(), diag, path.parent_path());
}

void apply_overrides(YAML::Node& root, const std::string& prefix,
                     const std::vector<std::pair<std::string, std::string>>& overrides,
                     Diagnostics& diag) {
  for (const auto& [key, value] : overrides) {
    if (key.rfind(prefix, 0) != 0) continue;
    const std::string rest = key.substr(prefix.size());
    if (rest.empty()) continue;
    std::vector<std::string> parts;
    std::string part;
    std::istringstream is(rest);
    while (std::getline(is, part, '.')) parts.push_back(part);
    YAML::Node value_node;
    try {
      value_node = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      diag.add({"--set", key, 0, "'" + value + "'", "a YAML scalar or [list]"});
      continue;
    }
    // Walk by reassignment of node handles (yaml-cpp nodes are references into the tree).
    std::vector<YAML::Node> chain{root};
    bool ok = true;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node cur = chain.back();
      if (cur.IsScalar()) {
        diag.add({"--set", key, 0, "a value at '" + parts[i] + "'", "a path through mappings"});
        ok = false;
        break;
      }
      if (const auto idx = sequence_index(cur, parts[i]))
        chain.push_back(cur[*idx]);
      else
        chain.push_back(cur[parts[i]]);
    }
    if (!ok) continue;
    YAML::Node parent = chain.back();
    if (parent.IsScalar()) {
      diag.add(
          {"--set", key, 0, "a value where a mapping was expected", "a path through mappings"});
      continue;
    }
    if (const auto idx = sequence_index(parent, parts.back()))
      parent[*idx] = value_node;
    else
      parent[parts.back()] = value_node;
  }
}

MapReader::MapReader(YAML::Node node, std::string file, std::string path, Diagnostics& diag)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), diag_(&diag) {
  valid_ = !node_.IsDefined() || node_.IsNull() || node_.IsMap();
  if (!valid_) {
    diag_->add({file_, path_, mark_line(node_), describe_node(node_), "a mapping of keys"});
  }
}

bool MapReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

std::string MapReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int MapReader::line() const {
  return mark_line(node_);
}

int MapReader::line_of(const std::string& key) const {
  if (!node_.IsMap()) return line();
  // The key's own mark: iterate to find the key node.
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return mark_line(it->first);
  return line();
}

int MapReader::line_of_path(const std::string& path) const {
  // A chain of handles, not one reassigned handle: assigning a yaml-cpp node writes the tree.
  std::vector<YAML::Node> chain{node_};
  int ln = line();
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t dot = std::min(path.find('.', from), path.size());
    std::string seg = path.substr(from, dot - from);
    from = dot + 1;
    long index = -1;
    if (const auto br = seg.find('['); br != std::string::npos) {
      index = std::strtol(seg.c_str() + br + 1, nullptr, 10);
      seg.resize(br);
    }
    const YAML::Node n = chain.back();
    if (!n.IsMap()) break;
    auto it = n.begin();
    while (it != n.end() && !(it->first.IsScalar() && it->first.Scalar() == seg)) ++it;
    if (it == n.end()) break;
    ln = mark_line(it->first);
    chain.push_back(it->second);
    if (index >= 0) {
      const YAML::Node list = chain.back();
      if (!list.IsSequence() || static_cast<std::size_t>(index) >= list.size()) break;
      chain.push_back(list[static_cast<std::size_t>(index)]);
      ln = mark_line(chain.back());
    }
  }
  return ln;
}

void MapReader::problem(const std::string& key, const std::string& found,
                        const std::string& allowed) {
  const int ln = line_of(key);
  diag_->add(
      {ln == 0 && has(key) ? std::string("--set") : file_, key_path(key), ln, found, allowed});
}

YAML::Node MapReader::node(const std::string& key) {
  read_.insert(key);
  if (!node_.IsMap()) return YAML::Node();
  return node_[key];
}

double MapReader::number(const std::string& key, Range range, std::optional<double> def) {
  read_.insert(key);
  if (!has(key)) {
    if (def) return *def;
    problem(key, "no value (missing key)", range.describe());
    return std::nan("");
  }
  const YAML::Node n = node_[key];
  double x = 0.0;
  if (!n.IsScalar() || !parse_double(n.Scalar(), x)) {
    problem(key, describe_node(n), range.describe());
    return def ? *def : std::nan("");
  }
  if (!range.contains(x) || !std::isfinite(x)) {
    problem(key, n.Scalar(), range.describe());
    return def ? *def : std::nan("");
  }
  return x;
}

int MapReader::integer(const std::string& key, int min, int max, std::optional<int> def) {
  read_.insert(key);
  const std::string allowed = Range::closed(min, max).describe_whole();
  if (!has(key)) {
    if (def) return *def;
    problem(key, "no value (missing key)", allowed);
    return min;
  }
  const YAML::Node n = node_[key];
  long long v = 0;
  const std::string s = n.IsScalar() ? n.Scalar() : std::string();
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (!n.IsScalar() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v < min || v > max) {
    problem(key, describe_node(n), allowed);
    return def ? *def : min;
  }
  return static_cast<int>(v);
}

bool MapReader::boolean(const std::string& key, std::optional<bool> def) {
  read_.insert(key);
  if (!has(key)) {
    if (def) return *def;
    problem(key, "no value (missing key)", "true or false");
    return false;
  }
  const YAML::Node n = node_[key];
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  }
  problem(key, describe_node(n), "true or false");
  return def.value_or(false);
}

std::string MapReader::string(const std::string& key, std::optional<std::string> def,
                              const std::vector<std::string>& choices) {
  read_.insert(key);
  std::string allowed = "text";
  if (!choices.empty()) {
    allowed = "one of";
    for (std::size_t i = 0; i < choices.size(); ++i) allowed += (i ? ", " : " ") + choices[i];
  }
  if (!has(key)) {
    if (def) return *def;
    problem(key, "no value (missing key)", allowed);
    return {};
  }
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) {
    problem(key, describe_node(n), allowed);
    return def.value_or("");
  }
  const std::string& s = n.Scalar();
  if (!choices.empty()) {
    bool found = false;
    for (const auto& c : choices) found = found || c == s;
    if (!found) {
      problem(key, "'" + s + "'", allowed);
      return def.value_or(choices.front());
    }
  }
  return s;
}

std::vector<double> MapReader::numbers(const std::string& key, Range range, std::size_t min_size,
                                       std::size_t max_size,
                                       std::optional<std::vector<double>> def) {
  read_.insert(key);
  const std::string allowed =
      fmt::format("a list of {} to {} items, each {}", min_size, max_size, range.describe());
  if (!has(key)) {
    if (def) return *def;
    problem(key, "no value (missing key)", allowed);
    return {};
  }
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() < min_size || n.size() > max_size) {
    problem(key, describe_node(n), allowed);
    return def.value_or(std::vector<double>{});
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double x = 0;
    if (!n[i].IsScalar() || !parse_double(n[i].Scalar(), x) || !range.contains(x)) {
      diag_->add({file_, key_path(key) + "[" + std::to_string(i) + "]", mark_line(n[i]),
                  describe_node(n[i]), range.describe()});
      x = std::nan("");
    }
    out.push_back(x);
  }
  return out;
}

std::vector<std::vector<double>> MapReader::table(const std::string& key, std::size_t columns,
                                                  std::size_t min_rows, bool required) {
  read_.insert(key);
  const std::string allowed =
      fmt::format("a list of at least {} rows [{} numbers]", min_rows, columns);
  if (!has(key)) {
    if (required) problem(key, "no value (missing key)", allowed);
    return {};
  }
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() < min_rows) {
    problem(key, describe_node(n), allowed);
    return {};
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node row = n[i];
    std::vector<double> r;
    bool ok = row.IsSequence() && row.size() == columns;
    for (std::size_t j = 0; ok && j < columns; ++j) {
      double x = 0;
      ok = row[j].IsScalar() && parse_double(row[j].Scalar(), x) && std::isfinite(x);
      r.push_back(x);
    }
    if (!ok) {
      diag_->add({file_, key_path(key) + "[" + std::to_string(i) + "]", mark_line(row),
                  describe_node(row), fmt::format("[{} finite numbers]", columns)});
      continue;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

MapReader MapReader::map(const std::string& key, bool required) {
  read_.insert(key);
  if (!has(key)) {
    if (required) problem(key, "no value (missing key)", "a mapping of keys");
    return MapReader(YAML::Node(), file_, key_path(key), *diag_);
  }
  return MapReader(node_[key], file_, key_path(key), *diag_);
}

void MapReader::finish() {
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    if (!read_.count(k)) {
      std::string known;
      for (const auto& r : read_) known += (known.empty() ? "" : ", ") + r;
      const int ln = mark_line(it->first);
      diag_->add({ln == 0 ? std::string("--set") : file_, key_path(k), ln,
                  "unknown key '" + k + "'",
                  known.empty() ? std::string("no keys here") : "one of: " + known});
    }
  }
}

}  // namespace iwdsim::io
