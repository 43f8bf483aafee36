// Validated reading of YAML mappings (error lines of docs/interface.md).
#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "io/input_file.hpp"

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

// What a range allows, said so that a refused infinity or huge number sees why: the ranges'
// open ends stop at 1e300 ("a number > 0" would not explain refusing .inf or 1e306).
std::string allowed_for(const Range& r, double x) {
  std::string d = r.describe();
  if (std::isfinite(x) && std::fabs(x) <= 1e300) return d;
  if (d.rfind("a number", 0) == 0) d = "a finite number" + d.substr(8);
  // Only an open end stops at 1e300; a bounded range says its own bounds.
  if (std::isfinite(x) && (r.min < -1e299 || r.max > 1e299)) d += " (at most 1e300 in magnitude)";
  return d;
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

namespace {

/// A limit of docs/interface.md exceeded while scanning: stops the scan at once.
struct LimitExceeded {
  int line;
  std::string found, allowed;
};

/// A first pass over the YAML events, before yaml-cpp builds its tree (which for a million-item
/// list takes a gigabyte): counts nodes (an alias as the nodes it stands for), bounds the
/// nesting, and finds keys given twice in one mapping and documents after the first.
class YamlScan final : public YAML::EventHandler {
 public:
  YamlScan(const std::string& name, Diagnostics& diag) : name_(name), diag_(diag) {}
  /// The line where document `i` (0-based) starts.
  int document_line(std::size_t i) const { return i < documents_.size() ? documents_[i] : 0; }

  void OnDocumentStart(const YAML::Mark& m) override { documents_.push_back(m.line + 1); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override { leaf(m, a, nullptr); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                const std::string& value) override {
    leaf(m, a, &value);
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    const auto it = anchors_.find(a);
    const Size size = it == anchors_.end() ? Size{1, 0} : it->second;
    begin_node(m, nullptr, size.nodes, size.depth);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                       YAML::EmitterStyle::value) override {
    open(m, a, false);
  }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a,
                  YAML::EmitterStyle::value) override {
    open(m, a, true);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  struct Size {
    std::size_t nodes;
    int depth;
  };
  struct Frame {
    bool is_map = false;
    bool expect_key = true;
    std::string label;  ///< the current child: its key, or [index]
    std::size_t index = 0;
    std::map<std::string, int> keys;  ///< key -> line
    YAML::anchor_t anchor = 0;
    std::size_t nodes_before = 0;
    int depth = 0, max_depth = 0;
  };

  std::string path_of(const std::string& key) const {
    std::string p;
    for (const Frame& f : frames_) {
      if (&f == &frames_.back()) break;
      if (f.is_map)
        p += (p.empty() ? "" : ".") + f.label;
      else
        p += f.label;
    }
    return p.empty() ? key : p + "." + key;
  }

  // A node starts at the current position: a key or value of the enclosing mapping, or an item.
  // `nodes` is what it counts for (an alias: its anchor's), `depth` how many lists and mappings
  // it nests (a scalar none).
  void begin_node(const YAML::Mark& m, const std::string* scalar, std::size_t nodes, int depth) {
    const int line = m.line + 1;
    nodes_ += nodes;
    if (nodes_ > kMaxYamlNodes)
      throw LimitExceeded{line, fmt::format("more than {} YAML nodes", kMaxYamlNodes),
                          fmt::format("at most {} nodes (items, keys and values; an alias counts "
                                      "as what it stands for)",
                                      kMaxYamlNodes)};
    const int d = static_cast<int>(frames_.size()) + depth;
    if (d > kMaxYamlDepth)
      throw LimitExceeded{line, fmt::format("lists or mappings nested {} deep", d),
                          fmt::format("nesting at most {} deep", kMaxYamlDepth)};
    if (frames_.empty()) return;
    Frame& f = frames_.back();
    f.max_depth = std::max(f.max_depth, d);
    if (!f.is_map) {
      f.label = "[" + std::to_string(f.index++) + "]";
      return;
    }
    if (!f.expect_key) {
      f.expect_key = true;
      return;
    }
    f.expect_key = false;
    f.label = scalar ? *scalar : std::string("?");
    if (!scalar) return;
    const auto [it, fresh] = f.keys.emplace(*scalar, line);
    if (!fresh && duplicates_ < 20) {
      ++duplicates_;
      diag_.add({name_, path_of(*scalar), line,
                 fmt::format("'{}' a second time (first at line {})", *scalar, it->second),
                 "each key once in a mapping"});
    }
  }

  void leaf(const YAML::Mark& m, YAML::anchor_t a, const std::string* scalar) {
    begin_node(m, scalar, 1, 0);
    if (a) anchors_[a] = {1, 0};
  }

  void open(const YAML::Mark& m, YAML::anchor_t a, bool is_map) {
    const std::size_t before = nodes_;
    begin_node(m, nullptr, 1, 1);
    Frame f;
    f.is_map = is_map;
    f.anchor = a;
    f.nodes_before = before;
    f.depth = f.max_depth = static_cast<int>(frames_.size()) + 1;
    frames_.push_back(std::move(f));
  }

  void close() {
    if (frames_.empty()) return;
    const Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (!frames_.empty())
      frames_.back().max_depth = std::max(frames_.back().max_depth, f.max_depth);
    if (f.anchor) anchors_[f.anchor] = {nodes_ - f.nodes_before, f.max_depth - f.depth + 1};
  }

  const std::string& name_;
  Diagnostics& diag_;
  std::vector<Frame> frames_;
  std::map<YAML::anchor_t, Size> anchors_;
  std::vector<int> documents_;
  std::size_t nodes_ = 0;
  int duplicates_ = 0;
};

}  // namespace

YamlFile load_yaml_string(const std::string& text, const std::string& name, Diagnostics& diag,
                          std::filesystem::path dir) {
  YamlFile f;
  f.name = name;
  f.dir = std::move(dir);
  if (text.size() > kMaxYamlBytes) {
    diag.add({name, "", 0, fmt::format("{} bytes of YAML", text.size()),
              fmt::format("a YAML file of at most 4 MiB ({} bytes)", kMaxYamlBytes)});
    return f;
  }
  const std::size_t before = diag.items().size();
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    YamlScan scan(name, diag);
    for (int doc = 0; parser.HandleNextDocument(scan); ++doc) {
      if (doc == 0) continue;
      // A second document: yaml-cpp's Load would keep the first and drop it without a word.
      diag.add({name, "", scan.document_line(1),
                fmt::format("a second YAML document (the first starts at line {})",
                            scan.document_line(0)),
                "one document per file (no second '---')"});
      break;
    }
  } catch (const LimitExceeded& e) {
    diag.add({name, "", e.line, e.found, e.allowed});
  } catch (const YAML::Exception& e) {
    diag.add({name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML (" + e.msg + ")",
              "YAML 1.2 text"});
  }
  if (diag.items().size() != before) return f;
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
  std::string text;
  if (!read_input_file(path, "YAML file", kMaxYamlBytes, text, diag)) {
    YamlFile f;
    f.name = path.string();
    return f;
  }
  return load_yaml_string(text, path.string(), diag, path.parent_path());
}

void apply_overrides(YAML::Node& root, const std::string& prefix,
                     const std::vector<std::pair<std::string, std::string>>& overrides,
                     Diagnostics& diag) {
  for (const auto& [key, value] : overrides) {
    if (key.rfind(prefix, 0) != 0) continue;
    const std::string rest = key.substr(prefix.size());
    if (rest.empty()) continue;
    const std::string option = "--set " + key + "=" + value;
    auto refuse = [&](const std::string& found, const std::string& allowed) {
      diag.add({option, "", 0, found, allowed});
    };
    std::vector<std::string> parts;
    std::string part;
    std::istringstream is(rest);
    while (std::getline(is, part, '.')) parts.push_back(part);
    if (rest.back() == '.' ||
        std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); })) {
      refuse("an empty key in '" + key + "'", "a key path of keys and list indices, a.b.0.c");
      continue;
    }
    if (value.find_first_not_of(" \t") == std::string::npos) {
      refuse("an empty value", "KEY.PATH=VALUE, the value a YAML scalar or flow list [1, 2]");
      continue;
    }
    YAML::Node value_node;
    try {
      value_node = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      refuse("'" + value + "' (malformed YAML: " + e.msg + ")",
             "a YAML scalar or flow list [1, 2]");
      continue;
    }
    // Walk by a chain of node handles (yaml-cpp nodes are references into the tree; assigning
    // a handle writes the tree). A list is indexed by number only: a text key on a list would
    // turn it into a mapping.
    std::vector<YAML::Node> chain{root};
    std::string walked = prefix.empty() ? std::string() : prefix.substr(0, prefix.size() - 1);
    bool ok = true;
    for (std::size_t i = 0; ok && i < parts.size(); ++i) {
      YAML::Node cur = chain.back();
      const std::string& p = parts[i];
      const std::string here = walked.empty() ? std::string("the top") : "'" + walked + "'";
      if (cur.IsScalar()) {
        refuse("a value (" + describe_node(cur) + ") at " + here + ", not a mapping or list",
               "a key path through mappings and lists");
        ok = false;
      } else if (cur.IsSequence()) {
        if (const auto idx = sequence_index(cur, p)) {
          if (i + 1 == parts.size())
            cur[*idx] = value_node;
          else
            chain.push_back(cur[*idx]);
        } else {
          refuse(fmt::format("'{}' as an index of {} ({})", p, here, describe_node(cur)),
                 cur.size() ? fmt::format("an index in [0, {}]", cur.size() - 1)
                            : std::string("no index (the list is empty)"));
          ok = false;
        }
      } else if (i + 1 == parts.size()) {
        cur[p] = value_node;
      } else {
        chain.push_back(cur[p]);
      }
      walked += (walked.empty() ? "" : ".") + p;
    }
    if (ok) diag.note_override(key, value);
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
  // "" is the mapping itself (a problem of the whole section, e.g. stop: {}): its own path.
  return path_.empty() || key.empty() ? path_ + key : path_ + "." + key;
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
  diag_->add({file_, key_path(key), line_of(key), found, allowed});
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
    problem(key, n.Scalar(), allowed_for(range, x));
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
                  describe_node(n[i]), allowed_for(range, x)});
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
      diag_->add({file_, key_path(k), ln, "unknown key '" + k + "'",
                  known.empty() ? std::string("no keys here") : "one of: " + known});
    }
  }
}

}  // namespace iwdsim::io
