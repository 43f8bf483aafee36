// Sizing (docs/sizing.md).
#include "campaign/sizing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>

#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "campaign/stats.hpp"
#include "io/diagnostics.hpp"
#include "io/result_dir.hpp"
#include "io/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Points of the first grid, from min to max (docs/sizing.md "Algorithm").
constexpr int kGridPoints = 5;
/// Points a refined grid puts between two neighbouring candidates.
constexpr int kRefinedPoints = 9;
/// The finest tolerance, as a fraction of max − min.
constexpr double kFinestTolerance = 1e-6;

const std::vector<std::string> kStatistics = {"mean", "p5", "p50", "p95", "max", "min"};
const std::vector<std::string> kMonotone = {"increasing", "decreasing", "none"};

const char* kFreeAllowed =
    "a list of one or two free variables: the first { key, min, max, tolerance } (minimised), "
    "the second { key, values } (swept)";
const char* kTargetsAllowed =
    "a list of one or more targets, each { figure, statistic, at_most or at_least, bound, "
    "monotone }";

std::string num(double x) {
  return fmt::format("{}", x);
}

/// A number's text in outputs: shortest round-trip, empty for none.
std::string csv_num(double x) {
  return std::isfinite(x) ? num(x) : "";
}

nlohmann::ordered_json ojnum(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}

Statistic statistic_named(const std::string& s) {
  for (std::size_t i = 0; i < kStatistics.size(); ++i)
    if (kStatistics[i] == s) return static_cast<Statistic>(i);
  return Statistic::mean;
}

const std::string& statistic_name(Statistic s) {
  return kStatistics[static_cast<std::size_t>(s)];
}

Monotone monotone_named(const std::string& s) {
  for (std::size_t i = 0; i < kMonotone.size(); ++i)
    if (kMonotone[i] == s) return static_cast<Monotone>(i);
  return Monotone::none;
}

const std::string& monotone_name(Monotone m) {
  return kMonotone[static_cast<std::size_t>(m)];
}

/// The name of a target's statistic in sizing.csv: "p95", "mean_ci95_high".
std::string statistic_column(const Target& t) {
  if (t.ci95) return t.at_most ? "mean_ci95_high" : "mean_ci95_low";
  return statistic_name(t.statistic);
}

/// The target's statistic of a summary (with ci95, the mean's bound on the safe side).
double statistic_of(const Target& t, const Summary& s) {
  if (t.ci95) return t.at_most ? s.ci95_high : s.ci95_low;
  switch (t.statistic) {
    case Statistic::mean:
      return s.mean;
    case Statistic::p5:
      return s.p5;
    case Statistic::p50:
      return s.p50;
    case Statistic::p95:
      return s.p95;
    case Statistic::max:
      return s.max;
    case Statistic::min:
      return s.min;
  }
  return kNaN;
}

/// A whole text as a finite number (a motor scale of the swept variable).
bool parse_number(const std::string& text, double& x) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, x);
  return !text.empty() && r.ec == std::errc() && r.ptr == e && std::isfinite(x);
}

bool meets(const Target& t, double v) {
  return std::isfinite(v) && (t.at_most ? v <= t.limit : v >= t.limit);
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
  if (f.key == kMotorScale) {
    dp.values.emplace_back("vehicle.motor.max_torque_nm", num(x * plan.base_max_torque_nm));
    dp.values.emplace_back("vehicle.motor.max_power_kw", num(x * plan.base_max_power_kw));
  } else {
    dp.values.emplace_back(f.key, text);
  }
}

/// Reads the free variables into `sp` (sp.minimised, sp.swept), problems into m's diagnostics.
void read_free(io::MapReader& m, SizingPlan& sp) {
  io::Diagnostics& diag = m.diagnostics();
  const YAML::Node fn = m.node("free");
  if (!fn.IsDefined() || fn.IsNull()) {
    m.problem("free", "no value (missing key)", kFreeAllowed);
    return;
  }
  if (!fn.IsSequence() || fn.size() == 0) {
    m.problem("free", fn.IsSequence() ? "an empty list" : io::describe_node(fn), kFreeAllowed);
    return;
  }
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
    f.key = v.string("key");
    if (!f.key.empty() && f.key != kMotorScale && !is_key_path(f.key))
      v.problem("key", "'" + f.key + "'",
                std::string("a dotted scenario key path, e.g. vehicle.cooling.flow_lpm, or ") +
                    kMotorScale);
    const bool scale = f.key == kMotorScale;
    if (i == 0) {
      f.min = v.number("min", scale ? io::Range::positive() : io::Range::any());
      f.max = v.number("max", io::Range::any());
      f.tolerance = v.number("tolerance", io::Range::positive());
      if (std::isfinite(f.min) && std::isfinite(f.max)) {
        if (!(f.min < f.max)) {
          v.problem("max", fmt::format("{} (not above min, {})", num(f.max), num(f.min)),
                    "a number > min");
        } else if (std::isfinite(f.tolerance) && f.tolerance < kFinestTolerance * (f.max - f.min)) {
          v.problem("tolerance",
                    fmt::format("{} (finer than (max − min)·{})", num(f.tolerance),
                                num(kFinestTolerance)),
                    fmt::format("a number >= {}", num(kFinestTolerance * (f.max - f.min))));
        }
      }
      sp.minimised = f;
    } else {
      const YAML::Node vs = v.node("values");
      const std::string allowed = scale ? "a list of one or more scales, each a number > 0"
                                        : "a list of one or more values, each a scalar";
      if (!vs.IsDefined() || vs.IsNull()) {
        v.problem("values", "no value (missing key)", allowed);
      } else if (!vs.IsSequence() || vs.size() == 0) {
        v.problem("values", vs.IsSequence() ? "an empty list" : io::describe_node(vs), allowed);
      } else {
        std::set<std::string> seen;
        for (std::size_t j = 0; j < vs.size(); ++j) {
          const std::string ek = fmt::format("values[{}]", j);
          double x = 0;
          if (!vs[j].IsScalar()) {
            diag.add(
                {m.file(), v.key_path(ek), v.line_of_path(ek), io::describe_node(vs[j]), allowed});
          } else if (scale && (!parse_number(vs[j].Scalar(), x) || !(x > 0) || !std::isfinite(x))) {
            diag.add({m.file(), v.key_path(ek), v.line_of_path(ek), "'" + vs[j].Scalar() + "'",
                      allowed});
          } else if (!seen.insert(vs[j].Scalar()).second) {
            diag.add({m.file(), v.key_path(ek), v.line_of_path(ek),
                      "'" + vs[j].Scalar() + "' a second time", "each value once"});
          } else {
            f.values.push_back(vs[j].Scalar());
          }
        }
      }
      sp.swept = f;
    }
    v.finish();
  }
}

void read_targets(io::MapReader& m, SizingPlan& sp) {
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
    const std::string stat = r.string("statistic", std::nullopt, kStatistics);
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
    t.monotone = monotone_named(r.string("monotone", "none", kMonotone));
    r.finish();
    sp.targets.push_back(t);
  }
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
  read_free(m, sp);
  read_targets(m, sp);
  m.finish();

  // The free variables' keys: not each other's, not the plan's set: (which every job shares).
  std::vector<std::pair<std::string, std::string>> free_keys;  // (scenario key, plan key path)
  auto note_keys = [&](const FreeVariable& f, const std::string& path) {
    for (const auto& k : keys_of(f)) {
      for (const auto& [other, where] : free_keys)
        if (other == k)
          diag.add({doc.name, path + ".key", m.line_of_path(path + ".key"),
                    fmt::format("'{}', which {} also sets", f.key, where),
                    "a key no other free variable sets"});
      for (const auto& s : set_sources)
        if (s.key == k)
          diag.add({doc.name, path + ".key", m.line_of_path(path + ".key"),
                    fmt::format("'{}', which set: also sets (line {})", f.key, s.line),
                    "a key the plan's set: leaves free"});
      if (k == "route.road" && !sp.routes.roads.empty())
        diag.add({doc.name, path + ".key", m.line_of_path(path + ".key"),
                  "'route.road', which roads: sets", "a key the plan's roads: leaves free"});
      free_keys.emplace_back(k, path);
    }
  };
  if (!sp.minimised.key.empty()) note_keys(sp.minimised, "free[0]");
  if (sp.swept && !sp.swept->key.empty()) note_keys(*sp.swept, "free[1]");
  diag.throw_if_any();

  // The base vehicle's motor, which motor_scale multiplies (after the plan's set:).
  try {
    const io::Scenario base =
        io::load_scenario(sp.routes.scenario_path, sp.routes.set, sp.routes.seeds.front());
    sp.base_max_torque_nm = base.vehicle.motor.max_torque_nm;
    sp.base_max_power_kw = base.vehicle.motor.max_power_w / 1e3;
  } catch (const io::InputError& e) {
    io::Diagnostics found;
    relocate_problems(e, m, set_sources, found);
    found.throw_if_any();
  }

  // The scenario of every grid point of every swept value, and of one point between grid points
  // (a key that takes whole numbers only is told here, not after the first jobs), loaded once,
  // each problem told at the plan's line of the bound or value that made it.
  const FreeVariable& f = sp.minimised;
  std::vector<double> xs;
  for (int i = 0; i < kGridPoints; ++i)
    xs.push_back(i + 1 == kGridPoints ? f.max : f.min + (f.max - f.min) * i / (kGridPoints - 1.0));
  xs.push_back(f.min + (f.max - f.min) / 3.0);
  Plan check = sp.routes;
  std::vector<std::vector<KeySource>> point_sources;
  const std::size_t cases = sp.swept ? sp.swept->values.size() : 1;
  for (std::size_t c = 0; c < cases; ++c)
    for (double x : xs) {
      const std::string* sv = sp.swept ? &sp.swept->values[c] : nullptr;
      check.points.push_back(candidate(sp, x, sv));
      std::vector<KeySource> src = sources_at(f, m,
                                              x == f.min   ? "free[0].min"
                                              : x == f.max ? "free[0].max"
                                                           : "free[0].key");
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
  return sp;
}

namespace {

/// Runs candidates on every route of the plan, one batch at a time.
class Evaluator {
 public:
  Evaluator(const SizingPlan& plan, int threads, sim::HandlingMaps& maps)
      : plan_(plan), threads_(threads), maps_(maps) {}

  std::vector<Evaluation> run(const std::vector<double>& xs, const std::string* swept_value,
                              const std::string& stage) {
    Plan batch = plan_.routes;
    batch.points.clear();
    for (double x : xs) batch.points.push_back(candidate(plan_, x, swept_value));
    std::vector<std::size_t> jobs(batch.jobs());
    std::iota(jobs.begin(), jobs.end(), std::size_t{0});
    const std::vector<JobResult> results = run_jobs(batch, jobs, threads_, maps_);
    jobs_ += results.size();
    const std::size_t per_point = batch.routes_per_point(), nfig = figure_defs().size();
    std::vector<Evaluation> out;
    for (std::size_t p = 0; p < xs.size(); ++p) {
      Evaluation e;
      e.x = xs[p];
      e.stage = stage;
      e.figures.assign(nfig, {});
      for (std::size_t r = 0; r < per_point; ++r) {
        const JobResult& jr = results[p * per_point + r];
        if (!jr.failure.empty()) ++e.failed;
        for (std::size_t fi = 0; fi < nfig; ++fi) e.figures[fi].push_back(jr.figures[fi]);
      }
      e.all_met = true;
      for (const Target& t : plan_.targets) {
        const double v = statistic_of(t, summarise(e.figures[t.column]));
        e.values.push_back(v);
        e.met.push_back(meets(t, v) ? 1 : 0);
        e.all_met = e.all_met && meets(t, v);
      }
      out.push_back(std::move(e));
    }
    return out;
  }
  std::size_t jobs() const { return jobs_; }

 private:
  const SizingPlan& plan_;
  int threads_;
  sim::HandlingMaps& maps_;
  std::size_t jobs_ = 0;
};

/// Indices of `c`'s evaluations in increasing x.
std::vector<std::size_t> by_x(const SizingCase& c) {
  std::vector<std::size_t> idx(c.evaluations.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t a, std::size_t b) { return c.evaluations[a].x < c.evaluations[b].x; });
  return idx;
}

/// The first place where target `ti`'s values, in increasing x over `idx`, move against its
/// declared direction by more than rounding (1e-9 relative); empty when they do not.
std::string monotone_violation(const SizingPlan& plan, const SizingCase& c, std::size_t ti,
                               const std::vector<std::size_t>& idx) {
  const Target& t = plan.targets[ti];
  const Evaluation* prev = nullptr;
  for (std::size_t i : idx) {
    const Evaluation& e = c.evaluations[i];
    if (!std::isfinite(e.values[ti])) continue;
    if (prev) {
      const double a = prev->values[ti], b = e.values[ti];
      const double eps = 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
      const bool against = t.monotone == Monotone::increasing ? b < a - eps : b > a + eps;
      if (against)
        return fmt::format("{} at {} = {}, {} at {}", num(a), plan.minimised.key, num(prev->x),
                           num(b), num(e.x));
    }
    prev = &e;
  }
  return "";
}

std::vector<double> interior(double lo, double hi) {
  std::vector<double> xs;
  for (int k = 1; k <= kRefinedPoints; ++k)
    xs.push_back(lo + (hi - lo) * k / (kRefinedPoints + 1.0));
  return xs;
}

SizingCase size_case(const SizingPlan& plan, const std::string* swept_value, Evaluator& ev,
                     const std::function<void(const std::string&)>& progress) {
  SizingCase c;
  if (swept_value) c.swept_value = *swept_value;
  const FreeVariable& f = plan.minimised;
  const std::size_t nt = plan.targets.size();
  const std::string where =
      swept_value ? fmt::format("{} = {}: ", plan.swept->key, *swept_value) : std::string();

  const std::string budget = fmt::format(
      "the search stopped at {} candidates (the most of one case) before its bracket was "
      "narrower than the tolerance",
      kMaxEvaluations);
  // Evaluates the candidates of `xs` not yet evaluated; "" when it did, else why it did not.
  auto evaluate = [&](const std::vector<double>& xs, const std::string& stage) -> std::string {
    std::vector<double> todo;
    for (double x : xs) {
      bool known = std::find(todo.begin(), todo.end(), x) != todo.end();
      for (const auto& e : c.evaluations) known = known || e.x == x;
      if (!known) todo.push_back(x);
    }
    if (todo.empty())
      return "the search stopped: no number lies between the candidates it would split";
    if (c.evaluations.size() + todo.size() > kMaxEvaluations) return budget;
    for (auto& e : ev.run(todo, swept_value, stage)) c.evaluations.push_back(std::move(e));
    if (progress)
      progress(fmt::format("size  {}{} {} candidates ({} in all, {} jobs)", where, stage,
                           todo.size(), c.evaluations.size(), ev.jobs()));
    return "";
  };

  std::vector<double> grid;
  for (int i = 0; i < kGridPoints; ++i)
    grid.push_back(i + 1 == kGridPoints ? f.max
                                        : f.min + (f.max - f.min) * i / (kGridPoints - 1.0));
  evaluate(grid, "grid");

  // Declared monotone targets checked against the grid; one that is not is searched as `none`.
  std::vector<char> monotone(nt, 0);
  {
    const std::vector<std::size_t> idx = by_x(c);
    for (std::size_t t = 0; t < nt; ++t) {
      if (plan.targets[t].monotone == Monotone::none) continue;
      const std::string v = monotone_violation(plan, c, t, idx);
      if (v.empty()) {
        monotone[t] = 1;
      } else {
        c.warnings.push_back(fmt::format(
            "target {} ({}) is declared {} in {} but is not on the grid ({}); searched as "
            "monotone: none",
            t + 1, plan.targets[t].describe(), monotone_name(plan.targets[t].monotone), f.key, v));
      }
    }
  }
  const bool all_monotone =
      std::all_of(monotone.begin(), monotone.end(), [](char m) { return m != 0; });

  bool exhausted = false;
  for (;;) {
    const std::vector<std::size_t> idx = by_x(c);
    std::size_t k = 0;
    while (k < idx.size() && !c.evaluations[idx[k]].all_met) ++k;
    if (k < idx.size()) {
      const Evaluation& hi = c.evaluations[idx[k]];
      c.met = true;
      c.answer = hi.x;
      c.answer_index = idx[k];
      if (k == 0) break;  // met at the lower bound: nothing below it to search
      const Evaluation& lo = c.evaluations[idx[k - 1]];
      if (hi.x - lo.x <= f.tolerance || exhausted) {
        c.below = lo.x;
        for (std::size_t t = 0; t < nt; ++t)
          if (!lo.met[t]) c.binding.push_back(t);
        break;
      }
      const std::string why = all_monotone ? evaluate({lo.x + (hi.x - lo.x) / 2}, "bisection")
                                           : evaluate(interior(lo.x, hi.x), "refined");
      if (!why.empty()) {
        exhausted = true;
        c.warnings.push_back(why);
      }
      continue;
    }
    // No candidate meets every target: refine between neighbours where one could (every target
    // met at one end or the other; with monotone targets there is at most one such gap).
    std::vector<double> xs;
    for (std::size_t i = 0; i + 1 < idx.size(); ++i) {
      const Evaluation& a = c.evaluations[idx[i]];
      const Evaluation& b = c.evaluations[idx[i + 1]];
      if (b.x - a.x <= f.tolerance) continue;
      bool could = true;
      for (std::size_t t = 0; t < nt; ++t) could = could && (a.met[t] || b.met[t]);
      if (could) {
        const auto in = interior(a.x, b.x);
        xs.insert(xs.end(), in.begin(), in.end());
      }
    }
    if (xs.empty()) break;
    const std::string why = evaluate(xs, "refined");
    if (!why.empty()) {
      c.warnings.push_back(why);
      break;
    }
  }

  // A target searched as monotone that the later candidates show is not.
  const std::vector<std::size_t> idx = by_x(c);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!monotone[t]) continue;
    const std::string v = monotone_violation(plan, c, t, idx);
    if (!v.empty())
      c.warnings.push_back(fmt::format(
          "target {} ({}) is declared {} in {} but is not over the candidates of the search "
          "({}); the answer assumed it was",
          t + 1, plan.targets[t].describe(), monotone_name(plan.targets[t].monotone), f.key, v));
  }
  // Each target's best value, and where.
  for (std::size_t t = 0; t < nt; ++t) {
    TargetBest b;
    b.value = kNaN;
    for (std::size_t i : idx) {
      const Evaluation& e = c.evaluations[i];
      b.met_somewhere = b.met_somewhere || e.met[t];
      const double v = e.values[t];
      if (!std::isfinite(v)) continue;
      if (!std::isfinite(b.value) || (plan.targets[t].at_most ? v < b.value : v > b.value)) {
        b.value = v;
        b.x = e.x;
      }
    }
    c.best.push_back(b);
    std::size_t none = 0;
    for (const auto& e : c.evaluations) none += std::isfinite(e.values[t]) ? 0 : 1;
    if (none > 0)
      c.warnings.push_back(fmt::format(
          "target {} ({}): no value at {} of {} candidates (the figure is none on every route "
          "there); counted as not met",
          t + 1, plan.targets[t].describe(), none, c.evaluations.size()));
  }
  for (const auto& e : c.evaluations)
    if (e.failed > 0)
      c.warnings.push_back(fmt::format(
          "at {} = {}: {} of {} jobs ended in a numerical failure; their figures are left out",
          f.key, num(e.x), e.failed, e.figures.empty() ? 0 : e.figures.front().size()));
  return c;
}

/// "target 1 (max_motor_outlet_c p95 <= 65)".
std::string target_name(const SizingPlan& plan, std::size_t t) {
  return fmt::format("target {} ({})", t + 1, plan.targets[t].describe());
}

std::string with_prefix(const SizingPlan& plan, const SizingCase& c, const std::string& w) {
  return c.swept_value ? fmt::format("{} = {}: {}", plan.swept->key, *c.swept_value, w) : w;
}

}  // namespace

Sizing run_sizing(const SizingPlan& plan, int threads, sim::HandlingMaps& maps,
                  const std::function<void(const std::string&)>& progress) {
  Evaluator ev(plan, threads, maps);
  Sizing s;
  if (plan.swept)
    for (const auto& v : plan.swept->values) s.cases.push_back(size_case(plan, &v, ev, progress));
  else
    s.cases.push_back(size_case(plan, nullptr, ev, progress));
  s.met = std::all_of(s.cases.begin(), s.cases.end(), [](const SizingCase& c) { return c.met; });
  for (std::size_t i = 0; plan.swept && i < s.cases.size(); ++i)
    if (s.cases[i].met && (!s.smallest || s.cases[i].answer < s.cases[*s.smallest].answer))
      s.smallest = i;
  s.jobs = ev.jobs();
  return s;
}

std::string sizing_json(const SizingPlan& plan, const Sizing& s) {
  const auto& defs = figure_defs();
  const FreeVariable& f = plan.minimised;
  nlohmann::ordered_json targets = nlohmann::ordered_json::array();
  for (const Target& t : plan.targets) {
    nlohmann::ordered_json j = {{"figure", t.figure}, {"statistic", statistic_name(t.statistic)}};
    j[t.at_most ? "at_most" : "at_least"] = t.limit;
    j["bound"] = t.ci95 ? "ci95" : "point";
    j["monotone"] = monotone_name(t.monotone);
    targets.push_back(j);
  }
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for (const SizingCase& c : s.cases) {
    nlohmann::ordered_json evals = nlohmann::ordered_json::array();
    for (const Evaluation& e : c.evaluations) {
      nlohmann::ordered_json tv = nlohmann::ordered_json::array();
      for (std::size_t t = 0; t < plan.targets.size(); ++t)
        tv.push_back({{"value", ojnum(e.values[t])}, {"met", e.met[t] != 0}});
      evals.push_back({{"x", e.x},
                       {"stage", e.stage},
                       {"failed_jobs", e.failed},
                       {"targets", tv},
                       {"met", e.all_met}});
    }
    nlohmann::ordered_json binding = nlohmann::ordered_json::array();
    if (c.below) {
      const Evaluation* lo = nullptr;
      for (const auto& e : c.evaluations)
        if (e.x == *c.below) lo = &e;
      for (std::size_t t : c.binding)
        binding.push_back({{"target", t + 1},
                           {"figure", plan.targets[t].figure},
                           {"statistic", statistic_column(plan.targets[t])},
                           {"value_below", ojnum(lo ? lo->values[t] : kNaN)},
                           {"limit", plan.targets[t].limit}});
    }
    nlohmann::ordered_json best = nlohmann::ordered_json::array();
    for (std::size_t t = 0; t < plan.targets.size(); ++t)
      best.push_back(
          {{"target", t + 1},
           {"met_somewhere", c.best[t].met_somewhere},
           {"best", ojnum(c.best[t].value)},
           {"at", std::isfinite(c.best[t].value) ? ojnum(c.best[t].x) : nlohmann::ordered_json()}});
    nlohmann::ordered_json at_answer = nlohmann::ordered_json();
    nlohmann::ordered_json targets_at = nlohmann::ordered_json();
    if (c.met) {
      at_answer = nlohmann::ordered_json::object();
      targets_at = nlohmann::ordered_json::array();
      const Evaluation& a = c.evaluations[c.answer_index];
      for (std::size_t t = 0; t < plan.targets.size(); ++t)
        targets_at.push_back({{"target", t + 1}, {"value", ojnum(a.values[t])}});
      for (std::size_t fi = 0; fi < defs.size(); ++fi)
        at_answer[defs[fi].column] = summary_json(a.figures[fi]);
    }
    nlohmann::ordered_json cw = nlohmann::ordered_json::array();
    for (const auto& w : c.warnings) {
      cw.push_back(w);
      warnings.push_back(with_prefix(plan, c, w));
    }
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    if (plan.swept) j["swept_value"] = *c.swept_value;
    j["met"] = c.met;
    j["answer"] = c.met ? ojnum(c.answer) : nlohmann::ordered_json();
    j["below"] = c.below ? ojnum(*c.below) : nlohmann::ordered_json();
    j["targets_at_answer"] = targets_at;
    j["binding"] = binding;
    j["targets_best"] = best;
    j["figures_at_answer"] = at_answer;
    j["evaluations"] = evals;
    j["warnings"] = cw;
    cases.push_back(j);
  }
  nlohmann::ordered_json swept = nlohmann::ordered_json();
  if (plan.swept) swept = {{"key", plan.swept->key}, {"values", plan.swept->values}};
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  for (const auto& d : defs) labels[d.column] = d.label;
  const nlohmann::ordered_json j = {
      {"format", "iwdsim-sizing"},
      {"format_version", 1},
      {"plan", fs::path(plan.routes.file).filename().string()},
      {"plan_hash", plan.routes.hash},
      {"scenario", plan.routes.scenario_path.filename().string()},
      {"seeds", plan.routes.seeds},
      {"roads", plan.routes.roads},
      {"minimised", {{"key", f.key}, {"min", f.min}, {"max", f.max}, {"tolerance", f.tolerance}}},
      {"swept", swept},
      {"targets", targets},
      {"met", s.met},
      {"smallest", s.smallest
                       ? nlohmann::ordered_json{{"swept_value", *s.cases[*s.smallest].swept_value},
                                                {"answer", s.cases[*s.smallest].answer}}
                       : nlohmann::ordered_json()},
      {"jobs", s.jobs},
      {"figures", labels},
      {"cases", cases},
      {"warnings", warnings}};
  return j.dump(1) + "\n";
}

std::string sizing_csv(const SizingPlan& plan, const Sizing& s) {
  std::string h = "evaluation,";
  if (plan.swept) h += plan.swept->key + ",";
  h += "stage," + plan.minimised.key + ",jobs,failed_jobs";
  for (std::size_t t = 0; t < plan.targets.size(); ++t)
    h += fmt::format(",target{0}_{1}_{2},target{0}_met", t + 1, plan.targets[t].figure,
                     statistic_column(plan.targets[t]));
  std::string out = h + ",met\n";
  std::size_t n = 0;
  for (const SizingCase& c : s.cases)
    for (const Evaluation& e : c.evaluations) {
      std::string row = fmt::format("{},", n++);
      if (plan.swept) row += *c.swept_value + ",";
      row += fmt::format("{},{},{},{}", e.stage, num(e.x),
                         e.figures.empty() ? 0 : e.figures.front().size(), e.failed);
      for (std::size_t t = 0; t < plan.targets.size(); ++t)
        row += fmt::format(",{},{}", csv_num(e.values[t]), e.met[t] ? 1 : 0);
      out += row + fmt::format(",{}\n", e.all_met ? 1 : 0);
    }
  return out;
}

std::string sizing_summary(const SizingPlan& plan, const Sizing& s) {
  const FreeVariable& f = plan.minimised;
  std::string o;
  o += fmt::format("  minimised      {} in [{}, {}], tolerance {}\n", f.key, num(f.min), num(f.max),
                   num(f.tolerance));
  if (plan.swept) {
    std::string vs;
    for (const auto& v : plan.swept->values) vs += (vs.empty() ? "" : ", ") + v;
    o += fmt::format("  swept          {} over {}\n", plan.swept->key, vs);
  }
  for (std::size_t t = 0; t < plan.targets.size(); ++t)
    o += fmt::format("  {}{}. {} (monotone: {})\n", t == 0 ? "targets        " : "               ",
                     t + 1, plan.targets[t].describe(), monotone_name(plan.targets[t].monotone));
  const std::size_t roads = std::max<std::size_t>(plan.routes.roads.size(), 1);
  std::size_t evals = 0;
  for (const auto& c : s.cases) evals += c.evaluations.size();
  o += fmt::format("  routes         {} seed{} × {} road{}; {} candidates, {} jobs\n",
                   plan.routes.seeds.size(), plan.routes.seeds.size() == 1 ? "" : "s", roads,
                   roads == 1 ? "" : "s", evals, s.jobs);
  for (const SizingCase& c : s.cases) {
    const std::string head = c.swept_value ? fmt::format("  at {} = {}\n    answer       ",
                                                         plan.swept->key, *c.swept_value)
                                           : std::string("  answer         ");
    const std::string indent(17, ' ');
    if (c.met) {
      o += head + fmt::format("{} = {}", f.key, num(c.answer));
      if (c.below) {
        o += fmt::format(" (met; at {} it fails:", num(*c.below));
        const Evaluation* lo = nullptr;
        for (const auto& e : c.evaluations)
          if (e.x == *c.below) lo = &e;
        for (std::size_t i = 0; i < c.binding.size(); ++i) {
          const std::size_t t = c.binding[i];
          o += fmt::format("{} {} is {}", i ? ";" : "", target_name(plan, t),
                           lo ? csv_num(lo->values[t]) : "?");
        }
        o += ")\n";
      } else {
        o += " (met; the lower bound: every target is met there)\n";
      }
      const Evaluation& a = c.evaluations[c.answer_index];
      for (std::size_t t = 0; t < plan.targets.size(); ++t)
        o += fmt::format("{}{}: {}\n", indent, target_name(plan, t), csv_num(a.values[t]));
    } else {
      o += head + fmt::format("none: no {} in [{}, {}] meets every target (met: false)\n", f.key,
                              num(f.min), num(f.max));
      for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const TargetBest& b = c.best[t];
        o += fmt::format("{}{}: {}; best {}{}\n", indent, target_name(plan, t),
                         b.met_somewhere ? "met at some candidates" : "met nowhere",
                         csv_num(b.value),
                         std::isfinite(b.value) ? fmt::format(" at {} = {}", f.key, num(b.x))
                                                : std::string(" (no value)"));
      }
    }
  }
  if (s.smallest)
    o += fmt::format("  smallest       {} = {} at {} = {}\n", f.key,
                     num(s.cases[*s.smallest].answer), plan.swept->key,
                     *s.cases[*s.smallest].swept_value);
  if (!s.met)
    o += fmt::format("  met            false: {}\n",
                     plan.swept ? "at some swept values no design within the bounds meets every "
                                  "target"
                                : "no design within the bounds meets every target");
  return o;
}

constexpr const char* kSizingDirHint =
    "hint: name a new folder with -o (a sizing replaces the whole folder it writes)";

void check_sizing_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_empty(dir, ec)) return;
  std::string command;
  // A fifo or folder in the manifest's place is refused at once (io/result_dir.hpp); a damaged
  // manifest is one of no command.
  if (const auto m = io::read_manifest(dir, kSizingDirHint)) {
    const io::JsonValue root = m->any_root();
    const auto c = root.json().is_object() ? root.optional_member("command") : std::nullopt;
    if (c && c->json().is_string()) command = c->string();
  }
  if (command == "size") return;
  io::Diagnostics d;
  d.add({dir.string(), "", 0,
         command.empty()
             ? std::string("a folder that iwdsim size did not write (no manifest.json of it)")
             : fmt::format("the result of `iwdsim {}`, not of iwdsim size", command),
         std::string("an absent or empty folder, or an earlier iwdsim size result; ") +
             kSizingDirHint});
  throw io::InputError(d);
}

}  // namespace iwdsim::campaign
