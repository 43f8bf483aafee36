// Parameter tables: every definition struct declares its fields once, with the key of the files
// (practical unit in the name), the unit, the default (the struct's own), the allowed range in
// file units and a one-line doc. The file readers (io::read_fields), the validation at model
// construction (check_fields) and `iwdsim check --list` (list_fields) all read the same table,
// so a range is written in exactly one place.
#pragma once

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/units.hpp"

namespace iwdsim::core {

/// Allowed interval of a number.
struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open_closed(double a, double b) { return {a, b, true, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  bool contains(double x) const;
  std::string describe() const;        ///< e.g. "a number > 0", "a number in [0, 1]"
  std::string describe_whole() const;  ///< e.g. "a whole number in [4, 1024]"
};

/// From file units to SI: SI value = file value × mul / div. Two factors so that a conversion
/// gives the very bits of the units.hpp function it stands for (rpm: x·π/30 as rpm_to_radps).
struct Scale {
  double mul = 1.0, div = 1.0;
  double to_si(double x) const { return x * mul / div; }
  double to_file(double x) const { return x * div / mul; }
};
inline constexpr Scale kFromKilo{1e3, 1.0};   ///< kW → W
inline constexpr Scale kFromKwh{3.6e6, 1.0};  ///< kWh → J
inline constexpr Scale kFromRpm{kPi, 30.0};   ///< rpm → rad/s
inline constexpr Scale kFromDeg{kPi, 180.0};  ///< deg → rad

/// One field of the definition struct `Def`. Numbers are stored in SI, read and shown in the
/// file's unit (`scale`); whole numbers and flags are stored as read. A list of numbers has its
/// range for each item; its shape is the reader's and the cross-field checks' business.
template <class Def>
struct Param {
  using Member =
      std::variant<double Def::*, int Def::*, long Def::*, bool Def::*, std::vector<double> Def::*>;
  const char* key;   ///< key in the files, e.g. "max_power_kw"
  const char* unit;  ///< unit of the file value, e.g. "kW"; "-" for a ratio
  Member member;     ///< the field
  Range range = {};  ///< allowed values in file units (whole numbers: a closed range)
  const char* doc = "";
  bool required = false;  ///< the files must give the key (the struct's default is for code)
  Scale scale = {};
  /// When set, the key exists only where this holds (read after the def's other keys, e.g.
  /// a model choice); elsewhere it is neither read nor checked.
  bool (*when)(const Def&) = nullptr;
  /// When set, the default is a marker outside the range meaning this (e.g. "ambient"): an
  /// absent key leaves it, and a field that still holds it is not checked.
  const char* absent = nullptr;
};

template <class Def>
using ParamTable = std::vector<Param<Def>>;

/// A value outside what is allowed, in the words of a file's error line (docs/interface.md).
struct ParamProblem {
  std::string key_path;  ///< key path in the files, e.g. "motor.max_power_kw", "axles[1].track_m"
  std::string found;     ///< e.g. "0", or "2 (not above mu_min = 3)"
  std::string allowed;   ///< e.g. "a number > 0"
  /// "KEY: found FOUND; allowed ALLOWED", the file's error line without "error: FILE:LINE: ".
  std::string to_string() const;
};

/// One row of `iwdsim check --list`.
struct ParamInfo {
  std::string key_path, unit, default_value, allowed, doc;
};

/// `prefix.key`, or `key` when the prefix is empty.
std::string join_key(const std::string& prefix, const std::string& key);
/// A number as the error lines show it ("%g").
std::string format_number(double x);

namespace detail {
/// Whether the SI value `si` is in `r` (file units) scaled to SI; unbounded ends stay unbounded.
bool in_range_si(const Range& r, const Scale& s, double si);
template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;
}  // namespace detail

/// Checks every field of `def` against `table`; key paths start with `prefix`.
template <class Def>
std::vector<ParamProblem> check_fields(const ParamTable<Def>& table, const Def& def,
                                       const std::string& prefix) {
  static const Def defaults{};
  std::vector<ParamProblem> out;
  for (const Param<Def>& p : table) {
    if (p.when && !p.when(def)) continue;
    const std::string path = join_key(prefix, p.key);
    std::visit(detail::Overload{
                   [&](double Def::*m) {
                     const double v = def.*m;
                     if (p.absent && v == defaults.*m) return;
                     if (!detail::in_range_si(p.range, p.scale, v))
                       out.push_back({path, format_number(p.scale.to_file(v)), p.range.describe()});
                   },
                   [&](int Def::*m) {
                     if (!p.range.contains(def.*m))
                       out.push_back({path, std::to_string(def.*m), p.range.describe_whole()});
                   },
                   [&](long Def::*m) {
                     if (!p.range.contains(static_cast<double>(def.*m)))
                       out.push_back({path, std::to_string(def.*m), p.range.describe_whole()});
                   },
                   [](bool Def::*) {},
                   [&](std::vector<double> Def::*m) {
                     const std::vector<double>& xs = def.*m;
                     for (std::size_t i = 0; i < xs.size(); ++i)
                       if (!detail::in_range_si(p.range, p.scale, xs[i]))
                         out.push_back({path + "[" + std::to_string(i) + "]",
                                        format_number(p.scale.to_file(xs[i])), p.range.describe()});
                   },
               },
               p.member);
  }
  return out;
}

/// Appends one row per field of `table`, defaults taken from `defaults`.
template <class Def>
void list_fields(const ParamTable<Def>& table, const Def& defaults, const std::string& prefix,
                 std::vector<ParamInfo>& out) {
  for (const Param<Def>& p : table) {
    ParamInfo row{join_key(prefix, p.key), p.unit, "", "", p.doc};
    std::visit(detail::Overload{
                   [&](double Def::*m) {
                     row.default_value = format_number(p.scale.to_file(defaults.*m));
                     row.allowed = p.range.describe();
                   },
                   [&](int Def::*m) {
                     row.default_value = std::to_string(defaults.*m);
                     row.allowed = p.range.describe_whole();
                   },
                   [&](long Def::*m) {
                     row.default_value = std::to_string(defaults.*m);
                     row.allowed = p.range.describe_whole();
                   },
                   [&](bool Def::*m) {
                     row.default_value = defaults.*m ? "true" : "false";
                     row.allowed = "true or false";
                   },
                   [&](std::vector<double> Def::*m) {
                     row.default_value = (defaults.*m).empty() ? "none" : "a list";
                     row.allowed = "a list, each " + p.range.describe();
                   },
               },
               p.member);
    if (p.absent) row.default_value = p.absent;
    if (p.required) row.default_value = "required";
    out.push_back(std::move(row));
  }
}

/// The row of `key` in `table` (std::logic_error when there is none: a programming error).
template <class Def>
const Param<Def>& param(const ParamTable<Def>& table, const std::string& key) {
  for (const Param<Def>& p : table)
    if (key == p.key) return p;
  throw std::logic_error("no parameter '" + key + "' in its table");
}

/// The problems as "KEY: found ...; allowed ..." lines.
std::vector<std::string> to_strings(const std::vector<ParamProblem>& problems);
/// Throws std::invalid_argument "invalid WHAT: problem; problem;" when there are problems (what
/// a model's constructor does with its definition's validate()).
void require_valid(const std::string& what, const std::vector<std::string>& problems);

}  // namespace iwdsim::core
