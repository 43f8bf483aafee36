// Sizing plans (docs/sizing.md "Plan files", "Errors"): reading and validating a plan, and the
// scenario overrides of a candidate.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "campaign/job.hpp"
#include "campaign/sizing.hpp"
#include "campaign/sizing_internal.hpp"
#include "core/motor.hpp"
#include "io/diagnostics.hpp"
#include "io/motor_file.hpp"
#include "io/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

namespace sizing_detail {

const std::vector<std::string>& statistic_names() {
  static const std::vector<std::string> names = {"mean", "p5", "p50", "p95", "max", "min"};
  return names;
}

const std::vector<std::string>& monotone_names() {
  static const std::vector<std::string> names = {"increasing", "decreasing", "none"};
  return names;
}

}  // namespace sizing_detail

using namespace sizing_detail;

namespace {

const char* kFreeAllowed =
    "a list of one or two free variables: the first { key, min, max, tolerance } (minimised), "
    "the second { key, values } (swept)";
const char* kTargetsAllowed =
    "a list of one or more targets, each { figure, statistic, at_most or at_least, bound, "
    "monotone }";

/// Scenario keys that every job of a sizing sets itself, whatever the plan says
/// (campaign::job_overrides, src/campaign/plan.cpp): a free variable may not name them.
struct ReservedKey {
  const char* key;
  const char* why;
};
constexpr ReservedKey kReservedKeys[] = {
    {"output.rate_hz", "which every job sets to 0 (no time series per job)"},
    {"route.seed", "which every job sets to its seed of seeds:"},
};

Statistic statistic_named(const std::string& s) {
  const auto& names = statistic_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) return static_cast<Statistic>(i);
  return Statistic::mean;
}

Monotone monotone_named(const std::string& s) {
  const auto& names = monotone_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) return static_cast<Monotone>(i);
  return Monotone::none;
}

/// The scenario keys a free variable sets.
std::vector<std::string> keys_of(const FreeVariable& f) {
  if (f.key == kMotorScale) return {"vehicle.motor.max_torque_nm", "vehicle.motor.max_power_kw"};
  return {f.key};
}

/// Where a free variable's keys are told for one candidate: at `key_path` of the plan.
std::vector<KeySource> sources_at(const FreeVariable& f, const io::MapReader& m,
                                  const std::string& key_path) {
  std::vector<KeySource> out;
  for (const auto& k : keys_of(f)) out.push_back({k, key_path, m.line_of_path(key_path)});
  return out;
}

void add_overrides(const SizingPlan& plan, const FreeVariable& f, const std::string& text, double x,
                   DesignPoint& dp) {
  if (f.is_catalogue()) {
    dp.values.emplace_back(f.key, value_text(f, x));
  } else if (f.key == kMotorScale) {
    dp.values.emplace_back("vehicle.motor.max_torque_nm", num(x * plan.base_max_torque_nm));
    dp.values.emplace_back("vehicle.motor.max_power_kw", num(x * plan.base_max_power_kw));
  } else {
    dp.values.emplace_back(f.key, text);
  }
}

/// A free variable's `key`: a dotted scenario key path or motor_scale, not empty, not a key
/// that every job sets itself.
void read_free_key(io::MapReader& v, FreeVariable& f) {
  f.key = v.string("key");
  if (!v.has("key") || !v.node("key").IsScalar()) return;  // told by string()
  const std::string allowed =
      std::string("a dotted scenario key path, e.g. vehicle.cooling.flow_lpm, or ") + kMotorScale;
  if (f.key.empty()) {
    v.problem("key", "'' (an empty key)", allowed);
    return;
  }
  if (f.key != kMotorScale && !is_key_path(f.key)) {
    v.problem("key", "'" + f.key + "'", allowed);
    return;
  }
  for (const ReservedKey& r : kReservedKeys)
    if (f.key == r.key) {
      v.problem("key", fmt::format("'{}', {}", f.key, r.why), "a key that sizing leaves free");
      f.key.clear();  // no further checks of a key that cannot be sized
    }
}

/// The minimised variable's bounds and tolerance.
void read_minimised(io::MapReader& v, FreeVariable& f) {
  const bool scale = f.key == kMotorScale;
  f.min = v.number("min", scale ? io::Range::positive() : io::Range::any());
  f.max = v.number("max", io::Range::any());
  f.tolerance = v.number("tolerance", io::Range::positive());
  if (!std::isfinite(f.min) || !std::isfinite(f.max)) return;
  if (!(f.min < f.max)) {
    v.problem("max", fmt::format("{} (not above min, {})", num(f.max), num(f.min)),
              "a number > min");
  } else if (std::isfinite(f.tolerance) && f.tolerance < kFinestTolerance * (f.max - f.min)) {
    v.problem(
        "tolerance",
        fmt::format("{} (finer than (max − min)·{})", num(f.tolerance), num(kFinestTolerance)),
        fmt::format("a number >= {}", num(kFinestTolerance * (f.max - f.min))));
  }
}

/// max over ω of T(ω)·ω of a piecewise-linear torque curve [W]: at a point, or inside a segment
/// of falling torque, where T = a + bω makes the power aω + bω² largest at ω = −a/(2b).
double curve_max_power_w(const core::TorqueCurve& c) {
  double best = 0.0;
  const auto& w = c.speed_radps;
  const auto& t = c.torque_nm;
  for (std::size_t i = 0; i < w.size(); ++i) best = std::max(best, w[i] * t[i]);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double b = (t[i + 1] - t[i]) / (w[i + 1] - w[i]);
    const double a = t[i] - b * w[i];
    if (!(b < 0.0)) continue;
    const double ws = -a / (2.0 * b);
    if (ws > w[i] && ws < w[i + 1]) best = std::max(best, a * ws + b * ws * ws);
  }
  return best;
}

const char* kCatalogueAllowed =
    "a list of one or more motor datasheet files (docs/motors.md), each once, relative to the "
    "plan's folder";

/// One datasheet of a catalogue, read (its own problems told at its own lines); false when it
/// could not be.
bool read_catalogue_entry(io::MapReader& m, io::MapReader& v, const fs::path& folder, std::size_t j,
                          std::set<std::string>& seen, CatalogueEntry& e) {
  io::Diagnostics& diag = m.diagnostics();
  const YAML::Node n = v.node("catalogue")[j];
  const std::string ek = fmt::format("catalogue[{}]", j);
  auto tell = [&](const std::string& found, const std::string& allowed) {
    diag.add({m.file(), v.key_path(ek), v.line_of_path(ek), found, allowed});
    return false;
  };
  if (!n.IsScalar()) return tell(io::describe_node(n), kCatalogueAllowed);
  const std::string text = n.Scalar();
  if (text.empty()) return tell("'' (an empty path)", kCatalogueAllowed);
  const fs::path file = fs::path(text).is_absolute() ? fs::path(text) : folder / text;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    return tell(fmt::format("'{}' (no such file: {})", text, file.lexically_normal().string()),
                kCatalogueAllowed);
  const fs::path same = fs::weakly_canonical(file, ec);
  if (!seen.insert((ec ? file.lexically_normal() : same).string()).second)
    return tell(fmt::format("'{}', a datasheet named a second time", text), kCatalogueAllowed);
  io::Diagnostics own;
  const io::MotorDatasheet ds = io::read_motor_datasheet(file, own);
  for (const io::Diagnostic& d : own.items()) diag.add(d);
  if (!own.empty()) return false;
  e.path = text;
  e.name = ds.name;
  e.mass_kg = ds.mass_kg > 0.0 ? ds.mass_kg : kNaN;
  e.mass_includes_inverter = ds.mass_includes_inverter;
  const core::TorqueCurve& s1 = ds.motor.ratings.continuous;
  e.rated_power_kw = s1.empty() ? kNaN : curve_max_power_w(s1) / 1e3;
  e.plan_index = j;
  return true;
}

/// The minimised variable as a catalogue: `key: vehicle.motor.datasheet`, `catalogue: [PATHS]`,
/// `order: mass | rated_power`; the datasheets read and put in the order of the search (equal
/// ones in the plan's order).
void read_catalogue(io::MapReader& m, io::MapReader& v, const fs::path& folder, FreeVariable& f) {
  if (!f.key.empty() && f.key != kDatasheetKey)
    v.problem("catalogue", fmt::format("a catalogue on key '{}'", f.key),
              fmt::format("a catalogue only with key {} (its values are motor datasheets)",
                          kDatasheetKey));
  for (const char* k : {"min", "max", "tolerance"})
    if (v.has(k)) {
      v.problem(k, fmt::format("{} beside a catalogue", k),
                "a catalogue variable { key, catalogue, order }: its candidates are the "
                "datasheets");
      v.accept(k);
    }
  const std::string order = v.string("order", "mass", {"mass", "rated_power"});
  f.order = order == "rated_power" ? CatalogueOrder::rated_power : CatalogueOrder::mass;
  const YAML::Node cn = v.node("catalogue");
  if (!cn.IsSequence() || cn.size() == 0) {
    v.problem("catalogue", cn.IsSequence() ? "an empty list" : io::describe_node(cn),
              kCatalogueAllowed);
    return;
  }
  if (cn.size() > kMaxEvaluations) {
    v.problem(
        "catalogue", fmt::format("a list of {} datasheets", cn.size()),
        fmt::format("at most {} datasheets (the most candidates of one case)", kMaxEvaluations));
    return;
  }
  const bool by_mass = f.order == CatalogueOrder::mass;
  std::set<std::string> seen;
  std::vector<CatalogueEntry> entries;
  for (std::size_t j = 0; j < cn.size(); ++j) {
    CatalogueEntry e;
    if (!read_catalogue_entry(m, v, folder, j, seen, e)) continue;
    const std::string ek = fmt::format("catalogue[{}]", j);
    if (by_mass && !std::isfinite(e.mass_kg)) {
      m.diagnostics().add({m.file(), v.key_path(ek), v.line_of_path(ek),
                           fmt::format("'{}' (the datasheet gives no mass_kg)", e.path),
                           "datasheets that each give mass_kg (order: mass), or order: "
                           "rated_power"});
    } else if (!by_mass && !std::isfinite(e.rated_power_kw)) {
      m.diagnostics().add(
          {m.file(), v.key_path(ek), v.line_of_path(ek),
           fmt::format("'{}' (the datasheet gives no continuous_torque: no rated power)", e.path),
           "datasheets that each give a continuous (S1) curve (order: rated_power), or order: "
           "mass"});
    } else {
      entries.push_back(e);
    }
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [by_mass](const CatalogueEntry& a, const CatalogueEntry& b) {
                     return by_mass ? a.mass_kg < b.mass_kg : a.rated_power_kw < b.rated_power_kw;
                   });
  if (entries.size() == cn.size()) f.catalogue = entries;
}

/// The swept variable's values: scalars, each once (numbers > 0 for motor_scale).
void read_swept_values(io::MapReader& m, io::MapReader& v, FreeVariable& f) {
  io::Diagnostics& diag = m.diagnostics();
  const bool scale = f.key == kMotorScale;
  const YAML::Node vs = v.node("values");
  const std::string allowed = scale ? "a list of one or more scales, each a number > 0"
                                    : "a list of one or more values, each a scalar";
  if (!vs.IsDefined() || vs.IsNull()) {
    v.problem("values", "no value (missing key)", allowed);
    return;
  }
  if (!vs.IsSequence() || vs.size() == 0) {
    v.problem("values", vs.IsSequence() ? "an empty list" : io::describe_node(vs), allowed);
    return;
  }
  std::set<std::string> seen;
  for (std::size_t j = 0; j < vs.size(); ++j) {
    const std::string ek = fmt::format("values[{}]", j);
    double x = 0;
    if (!vs[j].IsScalar()) {
      diag.add({m.file(), v.key_path(ek), v.line_of_path(ek), io::describe_node(vs[j]), allowed});
    } else if (scale && (!parse_number(vs[j].Scalar(), x) || !(x > 0) || !std::isfinite(x))) {
      diag.add({m.file(), v.key_path(ek), v.line_of_path(ek), "'" + vs[j].Scalar() + "'", allowed});
    } else if (!seen.insert(vs[j].Scalar()).second) {
      diag.add({m.file(), v.key_path(ek), v.line_of_path(ek),
                "'" + vs[j].Scalar() + "' a second time", "each value once"});
    } else {
      f.values.push_back(vs[j].Scalar());
    }
  }
}

/// The keys a catalogue plan's variables may not have (docs/sizing.md "Catalogue sizing"): the
/// datasheet key without a catalogue or as the swept variable, motor_scale beside a catalogue,
/// a catalogue on the swept variable. True when the variable is not read further.
bool refused_with_catalogue(io::MapReader& v, std::size_t i, bool catalogue, FreeVariable& f) {
  if (i == 1 && v.has("catalogue")) {
    v.problem("catalogue", "a catalogue on the swept variable",
              "a catalogue on the first free variable only (the swept one has values:)");
    v.accept("catalogue");
  }
  if (f.key == kDatasheetKey && i == 0 && !catalogue) {
    v.problem("key", fmt::format("'{}' without catalogue", f.key),
              "catalogue: [DATASHEET, ...] beside it (docs/sizing.md \"Catalogue sizing\")");
    for (const char* k : {"min", "max", "tolerance", "order"}) v.accept(k);
    return true;
  }
  if (f.key == kDatasheetKey && i == 1) {
    v.problem("key", fmt::format("'{}' as the swept variable", f.key),
              "the datasheets as the first variable's catalogue: (the swept variable another "
              "key, e.g. vehicle.gear.ratio)");
    v.accept("values");
    return true;
  }
  if (f.key == kMotorScale && i == 1 && catalogue) {
    v.problem("key",
              "'motor_scale' beside a catalogue (a datasheet motor's torque and power are its "
              "datasheet's)",
              "a swept key other than motor_scale, e.g. vehicle.gear.ratio");
    v.accept("values");
    return true;
  }
  return false;
}

/// Reads the free variables into `sp` (sp.minimised, sp.swept), problems into m's diagnostics.
/// True when the first variable has a catalogue.
bool read_free(io::MapReader& m, SizingPlan& sp) {
  io::Diagnostics& diag = m.diagnostics();
  const YAML::Node fn = m.node("free");
  if (!fn.IsDefined() || fn.IsNull()) {
    m.problem("free", "no value (missing key)", kFreeAllowed);
    return false;
  }
  if (!fn.IsSequence() || fn.size() == 0) {
    m.problem("free", fn.IsSequence() ? "an empty list" : io::describe_node(fn), kFreeAllowed);
    return false;
  }
  const bool catalogue = fn[0].IsMap() && fn[0]["catalogue"].IsDefined();
  for (std::size_t i = 2; i < fn.size(); ++i) {
    const std::string k = fmt::format("free[{}]", i);
    diag.add({m.file(), k, m.line_of_path(k),
              fmt::format("a free variable more than two ({} in all)", fn.size()), kFreeAllowed});
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(fn.size(), 2); ++i) {
    const std::string path = fmt::format("free[{}]", i);
    if (!fn[i].IsMap()) {
      diag.add({m.file(), path, m.line_of_path(path), io::describe_node(fn[i]),
                i == 0 ? "a mapping { key, min, max, tolerance }" : "a mapping { key, values }"});
      continue;
    }
    io::MapReader v(fn[i], m.file(), path, diag);
    FreeVariable f;
    read_free_key(v, f);
    if (refused_with_catalogue(v, i, catalogue, f)) {
      v.finish();
      continue;
    }
    if (i == 0) {
      if (catalogue)
        read_catalogue(m, v, sp.routes.folder, f);
      else
        read_minimised(v, f);
      sp.minimised = f;
    } else {
      read_swept_values(m, v, f);
      sp.swept = f;
    }
    v.finish();
  }
  return catalogue;
}

void read_targets(io::MapReader& m, SizingPlan& sp, bool catalogue) {
  io::Diagnostics& diag = m.diagnostics();
  const YAML::Node tn = m.node("targets");
  if (!tn.IsDefined() || tn.IsNull()) {
    m.problem("targets", "no value (missing key)", kTargetsAllowed);
    return;
  }
  if (!tn.IsSequence() || tn.size() == 0) {
    m.problem("targets", tn.IsSequence() ? "an empty list" : io::describe_node(tn),
              kTargetsAllowed);
    return;
  }
  std::vector<std::string> columns;
  for (const auto& d : figure_defs()) columns.emplace_back(d.column);
  for (std::size_t i = 0; i < tn.size(); ++i) {
    const std::string path = fmt::format("targets[{}]", i);
    if (!tn[i].IsMap()) {
      diag.add({m.file(), path, m.line_of_path(path), io::describe_node(tn[i]),
                "a mapping { figure, statistic, at_most or at_least, bound, monotone }"});
      continue;
    }
    io::MapReader r(tn[i], m.file(), path, diag);
    Target t;
    t.figure = r.string("figure", std::nullopt, columns);
    t.column = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), t.figure) -
                                        columns.begin());
    const std::string stat = r.string("statistic", std::nullopt, statistic_names());
    t.statistic = statistic_named(stat);
    const bool most = r.has("at_most"), least = r.has("at_least");
    if (most == least) {
      r.problem("", most ? "both at_most and at_least" : "neither at_most nor at_least",
                "exactly one of at_most: LIMIT or at_least: LIMIT");
      r.accept("at_most");
      r.accept("at_least");
    } else {
      t.at_most = most;
      t.limit = r.number(most ? "at_most" : "at_least", io::Range::any());
    }
    const std::string bound = r.string("bound", "point", {"point", "ci95"});
    t.ci95 = bound == "ci95";
    if (t.ci95 && r.has("statistic") && stat != "mean")
      r.problem("bound", fmt::format("'ci95' with statistic '{}'", stat),
                "point (a 95 % confidence bound is of the mean only: statistic mean)");
    t.monotone = monotone_named(r.string("monotone", "none", monotone_names()));
    if (catalogue && t.monotone != Monotone::none)
      r.problem("monotone", fmt::format("'{}' with a catalogue", monotone_name(t.monotone)),
                "none (a catalogue is searched datasheet by datasheet, in order: no "
                "monotonicity is assumed)");
    r.finish();
    sp.targets.push_back(t);
  }
}

/// a·b, or nullopt when it does not fit a std::size_t.
std::optional<std::size_t> times(std::size_t a, std::size_t b) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return std::nullopt;
  return a * b;
}

/// The most jobs the sizing of `sp` can run (every case at kMaxEvaluations candidates, each on
/// every route), told at the plan's `seeds` line when it is above kMaxSizingJobs.
void check_job_cap(const SizingPlan& sp, const io::MapReader& m, io::Diagnostics& diag) {
  const std::size_t cases = sp.swept ? std::max<std::size_t>(sp.swept->values.size(), 1) : 1;
  const std::size_t roads = std::max<std::size_t>(sp.routes.roads.size(), 1);
  const std::size_t candidates =
      sp.minimised.is_catalogue() ? sp.minimised.catalogue.size() : kMaxEvaluations;
  std::optional<std::size_t> n = times(cases, candidates);
  if (n) n = times(*n, roads);
  if (n) n = times(*n, sp.routes.seeds.size());
  if (n && *n <= kMaxSizingJobs) return;
  const std::string count = n ? fmt::format("{}", *n) : std::string("more than 2^64");
  diag.add({m.file(), "seeds", m.line_of("seeds"),
            fmt::format("up to {} jobs ({} case{} × {} candidates × {} road{} × {} seed{})", count,
                        cases, cases == 1 ? "" : "s", candidates, roads, roads == 1 ? "" : "s",
                        sp.routes.seeds.size(), sp.routes.seeds.size() == 1 ? "" : "s"),
            fmt::format("at most {} jobs (swept values × {} candidates × roads × seeds)",
                        kMaxSizingJobs, kMaxEvaluations)});
}

/// The free variables' keys: not each other's, not the plan's set: (which every job shares),
/// not route.road when roads: is given.
void check_free_keys(const SizingPlan& sp, const io::MapReader& m,
                     const std::vector<KeySource>& set_sources, io::Diagnostics& diag) {
  std::vector<std::pair<std::string, std::string>> free_keys;  // (scenario key, plan key path)
  auto note_keys = [&](const FreeVariable& f, const std::string& path) {
    for (const auto& k : keys_of(f)) {
      for (const auto& [other, where] : free_keys)
        if (other == k)
          diag.add({m.file(), path + ".key", m.line_of_path(path + ".key"),
                    fmt::format("'{}', which {} also sets", f.key, where),
                    "a key no other free variable sets"});
      for (const auto& s : set_sources)
        if (s.key == k)
          diag.add({m.file(), path + ".key", m.line_of_path(path + ".key"),
                    fmt::format("'{}', which set: also sets (line {})", f.key, s.line),
                    "a key the plan's set: leaves free"});
      if (k == "route.road" && !sp.routes.roads.empty())
        diag.add({m.file(), path + ".key", m.line_of_path(path + ".key"),
                  "'route.road', which roads: sets", "a key the plan's roads: leaves free"});
      free_keys.emplace_back(k, path);
    }
  };
  if (!sp.minimised.key.empty()) note_keys(sp.minimised, "free[0]");
  if (sp.swept && !sp.swept->key.empty()) note_keys(*sp.swept, "free[1]");
}

/// A problem of a free variable's candidate without its " (KEY=VALUE)": (free[i], the rest,
/// KEY); empty free[i] for another problem.
struct FreeProblem {
  std::string variable, found, key;
};

FreeProblem free_problem(const io::Diagnostic& d, const io::MapReader& m) {
  if (d.file != m.file() || d.key_path.rfind("free[", 0) != 0 || d.key_path.size() < 7) return {};
  const auto open = d.found.rfind(" (");
  const auto eq = d.found.find('=', open == std::string::npos ? 0 : open);
  if (open == std::string::npos || eq == std::string::npos || d.found.back() != ')') return {};
  return {d.key_path.substr(0, 7), d.found.substr(0, open),
          d.found.substr(open + 2, eq - open - 2)};
}

/// A problem that every candidate of a free variable has alike, whatever its value (a key the
/// scenario does not have), told once at the variable's key instead of once per grid point.
io::Diagnostics collapse_free_problems(const io::Diagnostics& in, const io::MapReader& m) {
  io::Diagnostics out;
  std::set<std::string> told;
  for (const io::Diagnostic& d : in.items()) {
    const FreeProblem fp = free_problem(d, m);
    std::size_t alike = 0;
    if (!fp.variable.empty())
      for (const io::Diagnostic& o : in.items()) {
        const FreeProblem op = free_problem(o, m);
        if (op.variable == fp.variable && op.found == fp.found && op.key == fp.key) ++alike;
      }
    io::Diagnostic t = d;
    if (alike > 1) {
      t.key_path = fp.variable + ".key";
      t.line = m.line_of_path(t.key_path);
      t.found = fp.found + " (" + fp.key + ")";
    }
    if (told.insert(t.to_string()).second) out.add(t);
  }
  return out;
}

/// The base vehicle's motor, which motor_scale multiplies (after the plan's set:).
void read_base_motor(SizingPlan& sp, const io::MapReader& m,
                     const std::vector<KeySource>& set_sources) {
  try {
    const io::Scenario base =
        io::load_scenario(sp.routes.scenario_path, sp.routes.set, sp.routes.seeds.front());
    sp.base_max_torque_nm = base.vehicle.motor.max_torque_nm;
    sp.base_max_power_kw = base.vehicle.motor.max_power_w / 1e3;
    if (sp.minimised.is_catalogue() && !core::has_datasheet_envelope(base.vehicle.motor)) {
      io::Diagnostics found;
      found.add({m.file(), "free[0].key", m.line_of_path("free[0].key"),
                 "a catalogue of datasheets for a base vehicle whose motor is given by its "
                 "parameters (max_torque_nm, max_power_kw, …), which a datasheet may not meet",
                 "a base scenario whose vehicle names a motor datasheet (docs/motors.md, \"In a "
                 "vehicle\"), or a plan's set: without those keys"});
      found.throw_if_any();
    }
  } catch (const io::InputError& e) {
    io::Diagnostics found;
    relocate_problems(e, m, set_sources, found);
    found.throw_if_any();
  }
}

/// The scenario of every grid point of every swept value, and of one point between grid points
/// (a key that takes whole numbers only is told here, not after the first jobs), loaded once,
/// each problem told at the plan's line of the bound or value that made it. Sets the plan's
/// hash and design keys.
void check_candidates(SizingPlan& sp, const fs::path& file, const io::MapReader& m,
                      const std::vector<KeySource>& set_sources) {
  const FreeVariable& f = sp.minimised;
  std::vector<double> xs;
  if (f.is_catalogue()) {
    for (std::size_t k = 0; k < f.catalogue.size(); ++k) xs.push_back(static_cast<double>(k));
  } else {
    xs = first_grid(f);
    xs.push_back(f.min + (f.max - f.min) / 3.0);
  }
  Plan check = sp.routes;
  std::vector<std::vector<KeySource>> point_sources;
  const std::size_t cases = sp.swept ? sp.swept->values.size() : 1;
  for (std::size_t c = 0; c < cases; ++c)
    for (double x : xs) {
      const std::string* sv = sp.swept ? &sp.swept->values[c] : nullptr;
      check.points.push_back(candidate(sp, x, sv));
      const std::string where =
          f.is_catalogue() ? fmt::format("free[0].catalogue[{}]",
                                         f.catalogue[static_cast<std::size_t>(x)].plan_index)
          : x == f.min     ? "free[0].min"
          : x == f.max     ? "free[0].max"
                           : "free[0].key";
      std::vector<KeySource> src = sources_at(f, m, where);
      if (sp.swept) {
        const auto more = sources_at(*sp.swept, m, fmt::format("free[1].values[{}]", c));
        src.insert(src.end(), more.begin(), more.end());
      }
      point_sources.push_back(src);
    }
  for (const auto& k : keys_of(f)) check.design_keys.push_back(k);
  if (sp.swept)
    for (const auto& k : keys_of(*sp.swept)) check.design_keys.push_back(k);
  try {
    check_plan(check, file, m, set_sources, point_sources);
  } catch (const io::InputError& e) {
    throw io::InputError(collapse_free_problems(e.diagnostics(), m));
  }
  sp.routes.hash = check.hash;
  sp.routes.design_keys = check.design_keys;
  sp.routes.handling_maps = 0;  // one per candidate vehicle: told by the search, not the plan
}

}  // namespace

std::string Target::describe() const {
  std::string s = figure + " " + statistic_name(statistic);
  if (ci95) s += at_most ? " (ci95 high)" : " (ci95 low)";
  return s + (at_most ? " <= " : " >= ") + num(limit);
}

DesignPoint candidate(const SizingPlan& plan, double x, const std::string* swept_value) {
  DesignPoint dp;
  add_overrides(plan, plan.minimised, num(x), x, dp);
  if (plan.swept && swept_value) {
    double s = 0;
    if (plan.swept->key == kMotorScale) parse_number(*swept_value, s);
    add_overrides(plan, *plan.swept, *swept_value, s, dp);
  }
  return dp;
}

SizingPlan load_sizing_plan(const fs::path& file) {
  io::Diagnostics diag;
  io::YamlFile doc = io::load_yaml_file(file, diag);
  diag.throw_if_any();
  SizingPlan sp;
  if (!doc.root.IsMap()) {
    diag.add({doc.name, "", 0, io::describe_node(doc.root), "a sizing plan mapping"});
    throw io::InputError(diag);
  }
  io::MapReader m(doc.root, doc.name, "", diag);
  const std::vector<KeySource> set_sources = read_plan_routes(m, doc, sp.routes);
  const bool catalogue = read_free(m, sp);
  read_targets(m, sp, catalogue);
  m.finish();
  check_free_keys(sp, m, set_sources, diag);
  if (!sp.routes.seeds.empty()) check_job_cap(sp, m, diag);
  diag.throw_if_any();
  read_base_motor(sp, m, set_sources);
  check_candidates(sp, file, m, set_sources);
  return sp;
}

}  // namespace iwdsim::campaign
