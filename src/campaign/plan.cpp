// Campaign plans (docs/campaigns.md "Plan files").
#include "campaign/plan.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include "io/diagnostics.hpp"
#include "io/input_file.hpp"
#include "io/interrupt.hpp"
#include "io/result_dir.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

namespace {

/// The most jobs a plan may have: a million (a campaign's rows stay under a gigabyte).
constexpr std::size_t kMaxJobs = 1000000;
/// Plan::jobs() and routes_per_point() saturate here (far above kMaxJobs, far below overflow).
constexpr std::size_t kMaxRealJobs = std::size_t{1} << 62;

/// A whole number in [0, kMaxSeed] from text; false when it is not one.
bool parse_seed_text(const std::string& t, std::uint64_t& out) {
  long long v = -1;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || v < 0 || v > io::kMaxSeed)
    return false;
  out = static_cast<std::uint64_t>(v);
  return true;
}

const std::string kSeedsAllowed = fmt::format(
    "a seed, a range FIRST..LAST or a list of seeds, each a whole number in [0, {}], no seed "
    "twice",
    io::kMaxSeed);

std::vector<std::uint64_t> read_seeds(io::MapReader& m) {
  const YAML::Node n = m.node("seeds");
  std::vector<std::uint64_t> seeds;
  if (!n.IsDefined() || n.IsNull()) {
    m.problem("seeds", "no value (missing key)", kSeedsAllowed);
    return seeds;
  }
  if (n.IsScalar()) {
    const std::string t = n.Scalar();
    const auto dots = t.find("..");
    std::uint64_t a = 0, b = 0;
    if (dots == std::string::npos) {
      if (parse_seed_text(t, a)) return {a};
    } else if (parse_seed_text(t.substr(0, dots), a) && parse_seed_text(t.substr(dots + 2), b)) {
      if (b < a) {
        m.problem("seeds", "'" + t + "' (its last seed is before its first)", kSeedsAllowed);
        return seeds;
      }
      if (b - a + 1 > kMaxJobs) {
        m.problem("seeds", fmt::format("'{}' ({} seeds)", t, b - a + 1),
                  fmt::format("at most {} seeds", kMaxJobs));
        return seeds;
      }
      for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
      return seeds;
    }
    m.problem("seeds", "'" + t + "'", kSeedsAllowed);
    return seeds;
  }
  if (n.IsSequence() && n.size() > 0 && n.size() <= kMaxJobs) {
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < n.size(); ++i) {
      std::uint64_t s = 0;
      const std::string key = fmt::format("seeds[{}]", i);
      if (!n[i].IsScalar() || !parse_seed_text(n[i].Scalar(), s)) {
        m.diagnostics().add(
            {m.file(), key, m.line_of_path(key), io::describe_node(n[i]), kSeedsAllowed});
      } else if (!seen.insert(s).second) {
        m.diagnostics().add({m.file(), key, m.line_of_path(key),
                             fmt::format("seed {} a second time", s), kSeedsAllowed});
      } else {
        seeds.push_back(s);
      }
    }
    return seeds;
  }
  m.problem("seeds",
            n.IsSequence() ? fmt::format("a list of {} seeds", n.size()) : io::describe_node(n),
            kSeedsAllowed);
  return seeds;
}

std::string shortest(double x) {
  return fmt::format("{}", x);
}

/// a·b, or nullopt when it exceeds `cap` (no overflow on the way: a and b are at most size_t).
std::optional<std::size_t> product_at_most(std::size_t a, std::size_t b, std::size_t cap) {
  std::size_t p = 0;
  if (__builtin_mul_overflow(a, b, &p) || p > cap) return std::nullopt;
  return p;
}

}  // namespace

OwnedKey campaign_sets_key(const std::string& key, bool roads_given, bool in_design) {
  // Every job runs its seed (seeds:) and no time series (output.rate_hz 0, docs/campaigns.md
  // §2); with roads:, its road. A plan that also sets them would label rows with what did not run.
  auto is_or_under = [&key](const std::string& owned) {
    return key == owned || key.rfind(owned + ".", 0) == 0;
  };
  if (is_or_under("route.seed"))
    return {"every job's route.seed is its seed from seeds:", "the routes' seeds in seeds:"};
  if (in_design && is_or_under("output.rate_hz"))
    return {"every job runs with output.rate_hz 0 (no time series)",
            "a design without output.rate_hz (set: gives the rate of --keep-runs' runs)"};
  if (roads_given && is_or_under("route.road"))
    return {"every job's route.road is its road from roads:",
            "the roads in roads:, or a design over route.road without roads:"};
  return {};
}

bool is_key_path(const std::string& k) {
  if (k.empty() || k.front() == '.' || k.back() == '.') return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return k.find("..") == std::string::npos;
}

std::size_t Plan::routes_per_point() const {
  return product_at_most(seeds.size(), std::max<std::size_t>(roads.size(), 1), kMaxRealJobs)
      .value_or(kMaxRealJobs);
}

std::size_t Plan::jobs() const {
  return product_at_most(points.size(), routes_per_point(), kMaxRealJobs).value_or(kMaxRealJobs);
}

Job job_at(const Plan& plan, std::size_t index) {
  Job j;
  j.index = index;
  const std::size_t per_point = plan.routes_per_point();
  j.point = index / per_point;
  const std::size_t r = index % per_point;
  j.road = r / plan.seeds.size();
  j.seed = plan.seeds[r % plan.seeds.size()];
  return j;
}

io::Overrides job_overrides(const Plan& plan, const Job& j) {
  io::Overrides o = plan.set;
  if (!plan.roads.empty()) o.emplace_back("route.road", plan.roads[j.road]);
  for (const auto& [key, value] : plan.points[j.point].values) {
    bool relative = false;
    for (const char* k : kPlanRelativeKeys) relative = relative || key == k;
    if (relative && !plan.folder.empty() && !value.empty() && fs::path(value).is_relative())
      o.emplace_back(key, (plan.folder / value).lexically_normal().string());
    else
      o.emplace_back(key, value);
  }
  o.emplace_back("output.rate_hz", "0");
  return o;
}

std::vector<std::vector<double>> latin_hypercube(const std::vector<LhsVariable>& vars,
                                                 std::size_t n, std::uint64_t seed) {
  // The generator's raw output only (std::mt19937_64 is specified bit for bit; the standard
  // distributions are not), so that the sample is the same with any standard library.
  std::mt19937_64 gen(seed);
  auto uniform01 = [&gen] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  auto below = [&gen](std::uint64_t bound) {  // uniform in [0, bound), by rejection
    const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                                std::numeric_limits<std::uint64_t>::max() % bound;
    std::uint64_t x = gen();
    while (x >= limit) x = gen();
    return x % bound;
  };
  std::vector<std::vector<double>> pts(n, std::vector<double>(vars.size()));
  for (std::size_t v = 0; v < vars.size(); ++v) {
    std::vector<std::size_t> perm(n);
    for (std::size_t i = 0; i < n; ++i) perm[i] = i;
    for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[below(i)]);  // Fisher–Yates
    for (std::size_t i = 0; i < n; ++i) {
      const double u = (static_cast<double>(perm[i]) + uniform01()) / static_cast<double>(n);
      pts[i][v] = vars[v].min + u * (vars[v].max - vars[v].min);
    }
  }
  return pts;
}

std::vector<KeySource> read_plan_routes(io::MapReader& m, const io::YamlFile& doc, Plan& p) {
  io::Diagnostics& diag = m.diagnostics();
  p.file = doc.name;
  std::error_code ec;
  p.folder = fs::absolute(doc.dir.empty() ? fs::path(".") : doc.dir, ec);
  const std::string scenario = m.has("scenario") ? m.string("scenario") : std::string();
  if (!m.has("scenario"))
    m.problem("scenario", "no value (missing key)",
              "a scenario file path, relative to the plan's folder");
  if (!scenario.empty()) {
    p.scenario_path = fs::path(scenario).is_absolute() ? fs::path(scenario) : doc.dir / scenario;
    if (!fs::is_regular_file(p.scenario_path))
      m.problem("scenario", "'" + scenario + "' (no such file)",
                "a scenario file, relative to the plan's folder");
  }
  p.seeds = read_seeds(m);

  if (m.has("roads")) {
    const YAML::Node rn = m.node("roads");
    if (!rn.IsSequence() || rn.size() == 0) {
      m.problem("roads", io::describe_node(rn), "a list of road presets (route.road)");
    } else {
      for (std::size_t i = 0; i < rn.size(); ++i) {
        const std::string key = fmt::format("roads[{}]", i);
        if (!rn[i].IsScalar() || rn[i].Scalar().empty())
          diag.add({doc.name, key, m.line_of_path(key), io::describe_node(rn[i]),
                    "a road preset name or road file"});
        else
          p.roads.push_back(rn[i].Scalar());
      }
    }
  }

  std::vector<KeySource> sources;  // for every key a job's scenario gets from the plan's set:
  if (m.has("set")) {
    io::MapReader set = m.map("set");
    if (set.valid())
      for (auto it = set.yaml().begin(); it != set.yaml().end(); ++it) {
        const std::string k = it->first.Scalar();
        set.accept(k);
        if (!is_key_path(k) || !it->second.IsScalar()) {
          set.problem(k, io::describe_node(it->second), "KEY.PATH: a scalar value");
          continue;
        }
        if (const OwnedKey o = campaign_sets_key(k, !p.roads.empty(), false); !o.why.empty()) {
          set.problem(
              k,
              fmt::format("'{}', a key the campaign sets itself ({})", it->second.Scalar(), o.why),
              o.instead);
          continue;
        }
        p.set.emplace_back(k, it->second.Scalar());
        sources.push_back({k, set.key_path(k), set.line_of(k)});
      }
  }
  return sources;
}

namespace {

/// Whether two design keys may constrain each other when a scenario is checked: keys of one
/// mapping (vehicle.motor.*), a section's own keys with its mappings' (vehicle.mass_kg with
/// vehicle.cooling.flow_lpm), and the solver's frame with the stop time and output rate. Keys of
/// different mappings are checked independently (docs/campaigns.md §1): the checks of
/// core::validate and io::load_scenario relate keys of one mapping, or a key to a list (axles),
/// which a design cannot vary.
bool related_keys(const std::string& a, const std::string& b) {
  auto parts = [](const std::string& k) {
    std::vector<std::string> v;
    std::size_t at = 0;
    for (;;) {
      const auto dot = k.find('.', at);
      v.push_back(k.substr(at, dot - at));
      if (dot == std::string::npos) return v;
      at = dot + 1;
    }
  };
  const auto pa = parts(a), pb = parts(b);
  if (pa[0] != pb[0]) {
    auto pair_is = [&](const char* x, const char* y) {
      return (pa[0] == x && pb[0] == y) || (pa[0] == y && pb[0] == x);
    };
    return pair_is("solver", "stop") || pair_is("solver", "output");
  }
  return pa.size() <= 2 || pb.size() <= 2 || pa[1] == pb[1];
}

}  // namespace

CheckCases grid_check_cases(const std::vector<std::string>& keys,
                            const std::vector<std::size_t>& counts, std::size_t roads) {
  // The keys (and route.road, when roads: is given) in groups of related keys (union-find).
  std::vector<std::string> names = keys;
  std::vector<std::size_t> n = counts;
  if (roads > 0) names.push_back("route.road"), n.push_back(roads);
  std::vector<std::size_t> group(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) group[i] = i;
  auto find = [&group](std::size_t i) {
    while (group[i] != i) i = group[i] = group[group[i]];
    return i;
  };
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
      if (related_keys(names[i], names[j])) group[find(i)] = find(j);
  // Point index of value indices: the first key slowest (load_plan's order).
  std::vector<std::size_t> stride(keys.size(), 1);
  for (std::size_t k = keys.size(); k-- > 1;)
    stride[k - 1] = stride[k] * std::max<std::size_t>(n[k], 1);
  CheckCases out;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> index;  // case -> its place
  for (std::size_t root = 0; root < names.size(); ++root) {
    if (find(root) != root) continue;
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (find(i) == root) members.push_back(i);
    // Every combination of the group's values, the other keys at their first value.
    out.groups.emplace_back();
    std::vector<std::size_t> idx(members.size(), 0);
    for (bool more = true; more;) {
      std::size_t point = 0, road = 0;
      for (std::size_t m = 0; m < members.size(); ++m) {
        if (members[m] < keys.size())
          point += idx[m] * stride[members[m]];
        else
          road = idx[m];
      }
      const auto [it, added] = index.emplace(std::make_pair(point, road), out.cases.size());
      if (added) out.cases.emplace_back(point, road);
      out.groups.back().push_back(it->second);
      more = false;
      for (std::size_t m = members.size(); m-- > 0;) {
        if (++idx[m] < std::max<std::size_t>(n[members[m]], 1)) {
          more = true;
          break;
        }
        idx[m] = 0;
      }
    }
  }
  return out;
}

namespace {

/// Where a plan's design is read: the plan so far (its routes read), its design mapping, and
/// where each design key is written.
struct DesignReader {
  const io::YamlFile& doc;
  io::Diagnostics& diag;
  Plan& p;
  std::vector<KeySource>& sources;

  /// A design key the plan may not have: not a key path, or one the campaign sets itself.
  bool refused(io::MapReader& r, const std::string& k) {
    if (!is_key_path(k)) {
      r.accept(k);
      r.problem(k, "'" + k + "'", "a dotted scenario key path, e.g. vehicle.gear.ratio");
      return true;
    }
    if (const OwnedKey o = campaign_sets_key(k, !p.roads.empty(), true); !o.why.empty()) {
      r.accept(k);
      r.problem(k, fmt::format("a key the campaign sets itself ({})", o.why), o.instead);
      return true;
    }
    return false;
  }

  /// The values of grid key `k` (each once).
  std::vector<std::string> grid_values(io::MapReader& g, const std::string& k,
                                       const YAML::Node& v) {
    std::vector<std::string> vs;
    if (!v.IsSequence() || v.size() == 0) {
      g.problem(k, v.IsSequence() ? "an empty list" : io::describe_node(v),
                "a list of one or more values");
      return vs;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string ek = fmt::format("{}[{}]", k, i);
      if (!v[i].IsScalar())
        diag.add(
            {doc.name, g.key_path(ek), g.line_of(k), io::describe_node(v[i]), "a scalar value"});
      else if (!seen.insert(v[i].Scalar()).second)
        diag.add({doc.name, g.key_path(ek), g.line_of(k), "'" + v[i].Scalar() + "' a second time",
                  "each value once"});
      else
        vs.push_back(v[i].Scalar());
    }
    return vs;
  }

  /// A full factorial, first key slowest; returns the number of values of each key.
  std::vector<std::size_t> grid(io::MapReader& d) {
    io::MapReader g = d.map("grid", true);
    std::vector<std::vector<std::string>> values;
    if (g.valid() && g.yaml().size() == 0)
      g.problem("", "an empty grid", "one or more keys, each with a list of values");
    if (g.valid())
      for (auto it = g.yaml().begin(); it != g.yaml().end(); ++it) {
        const std::string k = it->first.Scalar();
        g.accept(k);
        if (refused(g, k)) continue;
        const std::vector<std::string> vs = grid_values(g, k, it->second);
        if (vs.empty() && (!it->second.IsSequence() || it->second.size() == 0)) continue;
        p.design_keys.push_back(k);
        values.push_back(vs);
        sources.push_back({k, g.key_path(k), g.line_of(k)});
      }
    // Counted without overflow (64 keys of 2 values are 2^64 points, not 0) and capped before
    // any point is made.
    std::optional<std::size_t> points = 1;
    double points_real = 1;  // for the message only
    std::vector<std::size_t> counts;
    for (const auto& vs : values) {
      counts.push_back(std::max<std::size_t>(vs.size(), 1));
      points_real *= static_cast<double>(counts.back());
      if (points) points = product_at_most(*points, counts.back(), kMaxJobs);
    }
    const std::size_t routes = std::max<std::size_t>(p.routes_per_point(), 1);
    if (!points) {
      g.problem("",
                fmt::format("{:.4g} design points (the product of the numbers of values of {} "
                            "keys)",
                            points_real, values.size()),
                fmt::format("at most {} design points", kMaxJobs));
    } else if (*points > kMaxJobs / routes) {
      g.problem("",
                fmt::format("{} design points × {} routes = {:.4g} jobs", *points, routes,
                            static_cast<double>(*points) * static_cast<double>(routes)),
                fmt::format("at most {} jobs (design points × roads × seeds)", kMaxJobs));
    } else if (!values.empty() && diag.empty()) {
      p.points.reserve(*points);
      for (std::size_t c = 0; c < *points; ++c) {
        if (c % 4096 == 0) io::throw_if_interrupted();
        DesignPoint dp;
        std::size_t rest = c;
        std::vector<std::size_t> idx(values.size());
        for (std::size_t k = values.size(); k-- > 0;) {
          idx[k] = rest % counts[k];
          rest /= counts[k];
        }
        for (std::size_t k = 0; k < values.size(); ++k)
          dp.values.emplace_back(p.design_keys[k], values[k][idx[k]]);
        p.points.push_back(std::move(dp));
      }
    }
    g.finish();
    return counts;
  }

  /// A Latin-hypercube sample.
  void latin(io::MapReader& d) {
    io::MapReader l = d.map("latin_hypercube", true);
    const int n = l.integer("points", 1, 100000);
    const int seed = l.integer("seed", 0, static_cast<int>(io::kMaxSeed), 1);
    io::MapReader keys = l.map("keys", true);
    std::vector<LhsVariable> vars;
    if (keys.valid() && keys.yaml().size() == 0)
      keys.problem("", "no keys", "one or more keys, each with bounds [MIN, MAX]");
    if (keys.valid())
      for (auto it = keys.yaml().begin(); it != keys.yaml().end(); ++it) {
        const std::string k = it->first.Scalar();
        if (refused(keys, k)) continue;
        const std::vector<double> b = keys.numbers(k, io::Range::any(), 2, 2);
        if (b.size() != 2) continue;
        if (!(b[0] < b[1])) {
          keys.problem(k, fmt::format("[{}, {}] (bounds reversed or equal)", b[0], b[1]),
                       "[MIN, MAX] with MIN < MAX");
          continue;
        }
        vars.push_back({k, b[0], b[1]});
        p.design_keys.push_back(k);
        sources.push_back({k, keys.key_path(k), keys.line_of(k)});
      }
    keys.finish();
    l.finish();
    if (n > 0 && !vars.empty() && diag.empty()) {
      for (const auto& pt :
           latin_hypercube(vars, static_cast<std::size_t>(n), static_cast<std::uint64_t>(seed))) {
        DesignPoint dp;
        for (std::size_t v = 0; v < vars.size(); ++v)
          dp.values.emplace_back(vars[v].key, shortest(pt[v]));
        p.points.push_back(std::move(dp));
      }
    }
  }
};

}  // namespace

Plan load_plan(const fs::path& file) {
  io::Diagnostics diag;
  io::YamlFile doc = io::load_yaml_file(file, diag);
  diag.throw_if_any();
  Plan p;
  p.file = doc.name;
  if (!doc.root.IsMap()) {
    diag.add({doc.name, "", 0, io::describe_node(doc.root), "a campaign plan mapping"});
    throw io::InputError(diag);
  }
  io::MapReader m(doc.root, doc.name, "", diag);
  std::vector<KeySource> sources = read_plan_routes(m, doc, p);

  // Design: a grid, a Latin-hypercube sample, or neither (the base scenario alone).
  std::optional<std::vector<std::size_t>> grid_counts;
  if (m.has("design")) {
    io::MapReader d = m.map("design", true);
    DesignReader read{doc, diag, p, sources};
    const bool grid = d.has("grid"), lhs = d.has("latin_hypercube");
    if (grid == lhs) {
      d.problem("", grid ? "both grid and latin_hypercube" : "neither grid nor latin_hypercube",
                "exactly one of grid (values of each key) or latin_hypercube");
      d.accept("grid");
      d.accept("latin_hypercube");
    } else if (grid) {
      grid_counts = read.grid(d);
    } else {
      read.latin(d);
    }
    d.finish();
  }
  m.finish();
  if (p.design_keys.empty() && diag.empty()) p.points.push_back({});
  if (diag.empty() && p.jobs() > kMaxJobs)
    diag.add(
        {doc.name, "", 0,
         fmt::format("{} jobs ({} design points × {} roads × {} seeds)", p.jobs(), p.points.size(),
                     std::max<std::size_t>(p.roads.size(), 1), p.seeds.size()),
         fmt::format("at most {} jobs (design points × roads × seeds)", kMaxJobs)});
  diag.throw_if_any();
  // A grid is checked per distinct value of independent keys (grid_check_cases); a
  // Latin-hypercube sample, whose every point has values of its own, per point.
  check_plan(
      p, file, m, sources, {},
      grid_counts ? grid_check_cases(p.design_keys, *grid_counts, p.roads.size()) : CheckCases{});
  return p;
}

void relocate_problems(const io::InputError& e, const io::MapReader& m,
                       const std::vector<KeySource>& sources, io::Diagnostics& out) {
  for (io::Diagnostic dd : e.diagnostics().items()) {
    for (const KeySource& ks : sources)
      if (dd.file.rfind("--set " + ks.key + "=", 0) == 0) {
        dd.found += " (" + dd.file.substr(6) + ")";
        dd.file = m.file();
        dd.key_path = ks.key_path;
        dd.line = ks.line;
        break;
      }
    if (dd.file.rfind("--set route.road=", 0) == 0) {
      dd.file = m.file();
      dd.key_path = "roads";
      dd.line = m.line_of("roads");
    }
    // One problem once: every design point that repeats it says the same.
    bool dup = false;
    for (const auto& o : out.items())
      if (o.to_string() == dd.to_string()) dup = true;
    if (!dup) out.add(dd);
  }
}

void check_plan(Plan& p, const fs::path& file, const io::MapReader& m,
                const std::vector<KeySource>& sources,
                const std::vector<std::vector<KeySource>>& point_sources, CheckCases cases) {
  // The scenarios of `cases`, each loaded once: a key the scenario does not have, or a value out
  // of its range, is told here, at the plan's line, before any job runs.
  auto relocate = [&](const io::InputError& e, io::Diagnostics& out) {
    relocate_problems(e, m, sources, out);
  };
  auto relocate_point = [&](const io::InputError& e, std::size_t pt, io::Diagnostics& out) {
    if (pt >= point_sources.size()) return relocate(e, out);
    std::vector<KeySource> all = point_sources[pt];
    all.insert(all.end(), sources.begin(), sources.end());
    relocate_problems(e, m, all, out);
  };
  if (cases.cases.empty()) {
    for (std::size_t pt = 0; pt < p.points.size(); ++pt) cases.cases.emplace_back(pt, 0);
    for (std::size_t r = 1; r < p.roads.size(); ++r) cases.cases.emplace_back(0, r);
  }
  io::Diagnostics found;
  // The vehicle (and environment) of each case, and whether the automatic driver drives it.
  using Vehicle = std::pair<core::VehicleDef, core::Environment>;
  std::vector<Vehicle> vehicles;        // distinct, in order of appearance
  std::vector<std::size_t> vehicle_of;  // per case: into vehicles
  bool any_auto = false;
  std::vector<Vehicle> auto_vehicles;  // distinct, driven by the automatic driver
  for (const auto& [pt, r] : cases.cases) {
    io::checkpoint("plan");  // SIGINT, SIGTERM: planning ends at once
    Job j;
    j.point = pt;
    j.road = r;
    j.seed = p.seeds.front();
    vehicle_of.push_back(0);
    try {
      const io::Scenario s = io::load_scenario(p.scenario_path, job_overrides(p, j), j.seed);
      const Vehicle v{s.vehicle, s.environment};
      auto place = [&v](std::vector<Vehicle>& list) {
        std::size_t i = 0;
        while (i < list.size() && !(list[i] == v)) ++i;
        if (i == list.size()) list.push_back(v);
        return i;
      };
      vehicle_of.back() = place(vehicles);
      if (s.driver.type == sim::DriverKind::kAuto) {
        any_auto = true;
        place(auto_vehicles);
      }
      if (s.driver.type == sim::DriverKind::kHuman)
        found.add({m.file(), "scenario", m.line_of("scenario"), "a scenario driven by a person",
                   "a scenario with an automatic, open-loop or replay driver"});
    } catch (const io::InputError& e) {
      relocate_point(e, pt, found);
    }
    if (found.items().size() > 50) break;
  }
  found.throw_if_any();
  if (cases.groups.empty()) {
    p.handling_maps = auto_vehicles.size();
  } else {
    // Independent groups make the vehicles of the product of their own: the driver's keys are
    // in a group of their own, so every vehicle is driven automatically when any case is.
    std::size_t maps = any_auto ? 1 : 0;
    for (const auto& g : cases.groups) {
      std::set<std::size_t> distinct;
      for (std::size_t c : g) distinct.insert(vehicle_of[c]);
      maps *= distinct.size();
    }
    p.handling_maps = maps;
  }
  std::string base_resolved;
  try {
    base_resolved = io::load_scenario(p.scenario_path, p.set, p.seeds.front()).resolved;
  } catch (const io::InputError& e) {
    relocate(e, found);
    found.throw_if_any();
  }
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  p.hash = io::sha256_hex(bytes.str() + "\n--- base scenario\n" + base_resolved);
}

}  // namespace iwdsim::campaign
