// Motor datasheet files (docs/motors.md): motors/NAME.yaml, its map inline or in a CSV file
// beside it, read through the YAML reader and io/csv.hpp; every problem at its file:line.
#include "io/motor_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/motor_loss.hpp"
#include "io/csv.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxPoints = 1000;  // points of a curve, speeds and torques of a map
constexpr int kMaxCellProblems = 20;      // bad cells told per map before the rest is summed up

// The line of a key of `m`, or of the mapping when the key is absent.
int line_at(const MapReader& m, const std::string& key) {
  return m.has(key) ? m.line_of(key) : m.line();
}

void add(MapReader& m, const std::string& key, const std::string& found,
         const std::string& allowed) {
  m.diagnostics().add({m.file(), m.key_path(key), line_at(m, key), found, allowed});
}

// Whether every value is finite (a number the reader refused is NaN).
bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The first index where `v` is not strictly increasing, or v.size().
std::size_t not_increasing_at(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) return i;
  return v.size();
}

// A curve's `speed_rpm`: from 0, strictly increasing, ending at `top_rpm` (`ends_at_top`: the
// peak curves) or at most at it. Empty when refused (told).
std::vector<double> read_speeds(MapReader& c, double top_rpm, bool ends_at_top) {
  const std::vector<double> rpm = c.numbers("speed_rpm", Range::non_negative(), 2, kMaxPoints);
  if (rpm.empty() || !all_finite(rpm)) return {};
  const std::size_t bad = not_increasing_at(rpm);
  const std::string top = core::format_number(top_rpm);
  if (rpm.front() != 0.0)
    add(c, "speed_rpm", "a first speed of " + core::format_number(rpm.front()),
        "speeds from 0 rpm");
  else if (bad < rpm.size())
    add(c, "speed_rpm",
        fmt::format("speed_rpm[{}] = {} (not above the one before)", bad,
                    core::format_number(rpm[bad])),
        "strictly increasing speeds");
  else if (ends_at_top ? rpm.back() != top_rpm : rpm.back() > top_rpm)
    add(c, "speed_rpm", "a last speed of " + core::format_number(rpm.back()),
        ends_at_top ? "a last speed of max_speed_rpm = " + top
                    : "speeds up to max_speed_rpm = " + top);
  else
    return rpm;
  return {};
}

// A torque curve over the speeds `rpm` (read_speeds): `torque_key`, as many torques >= 0.
core::TorqueCurve read_curve(MapReader& c, const std::string& torque_key,
                             const std::vector<double>& rpm) {
  core::TorqueCurve out;
  const std::vector<double> nm = c.numbers(torque_key, Range::non_negative(), 2, kMaxPoints);
  if (!nm.empty() && !rpm.empty() && nm.size() != rpm.size())
    add(c, torque_key, std::to_string(nm.size()) + " torques",
        std::to_string(rpm.size()) + " torques, one per speed_rpm entry");
  else if (!rpm.empty() && nm.size() == rpm.size() && all_finite(nm)) {
    for (double r : rpm) out.speed_radps.push_back(core::kFromRpm.to_si(r));
    out.torque_nm = nm;
  }
  return out;
}

// The map's axes and cells as read (file units: rpm, N·m; cells η or W), with the lines to tell.
struct RawMap {
  std::vector<double> speed_rpm, torque_nm, cells;
  std::string file;            // where the cells are (the YAML file or the CSV)
  int axis_line = 0;           // the torque axis (CSV header, or the YAML key)
  std::vector<int> row_lines;  // per speed row
  bool ok = false;             // read without problems
};

// The map from its CSV file: header `speed_rpm\torque_nm,<T_1>,...`, then `<rpm>,<cell>,...`.
RawMap read_map_csv(const fs::path& file, Diagnostics& diag) {
  RawMap m;
  m.file = file.string();
  const std::size_t before = diag.items().size();
  const bool read = read_csv_rows(
      file, diag,
      [&](const std::vector<std::string>& h) {
        m.axis_line = 1;
        if (h.empty() || h.front() != "speed_rpm\\torque_nm")
          diag.add({m.file, "", 1, "'" + (h.empty() ? std::string() : h.front()) + "'",
                    "a first header cell speed_rpm\\torque_nm, then the torques [N·m]"});
        for (std::size_t j = 1; j < h.size(); ++j) {
          const auto t = csv_cell_number(h[j]);
          if (!t || !std::isfinite(*t))
            diag.add({m.file, "", 1, fmt::format("header cell {} '{}'", j + 1, h[j]),
                      "a finite torque [N·m]"});
          m.torque_nm.push_back(t && std::isfinite(*t) ? *t : std::nan(""));
        }
        return true;
      },
      [&](const std::vector<double>& row, int line) {
        m.speed_rpm.push_back(row.front());
        m.row_lines.push_back(line);
        m.cells.insert(m.cells.end(), row.begin() + 1, row.end());
        return true;
      });
  if (read && m.axis_line == 0)
    diag.add({m.file, "", 0, "no header line", "a header speed_rpm\\torque_nm,<torques>"});
  m.ok = read && diag.items().size() == before;
  return m;
}

// The map inline: `speed_rpm`, `torque_nm` and `rows` (one row of cells per speed).
RawMap read_map_inline(MapReader& mp) {
  RawMap m;
  m.file = mp.file();
  const std::size_t before = mp.diagnostics().items().size();
  m.speed_rpm = mp.numbers("speed_rpm", Range::any(), 2, kMaxPoints);
  m.torque_nm = mp.numbers("torque_nm", Range::any(), 2, kMaxPoints);
  m.axis_line = line_at(mp, "torque_nm");
  const YAML::Node rows = mp.node("rows");
  const std::string allowed =
      fmt::format("a list of {} rows (one per speed_rpm entry) of {} numbers", m.speed_rpm.size(),
                  m.torque_nm.size());
  if (!rows.IsDefined() || rows.IsNull()) {
    add(mp, "rows", "no value (missing key)", allowed);
  } else if (!rows.IsSequence() || rows.size() != m.speed_rpm.size()) {
    add(mp, "rows", rows.IsSequence() ? std::to_string(rows.size()) + " rows" : describe_node(rows),
        allowed);
  } else {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const YAML::Node r = rows[i];
      const int line = static_cast<int>(r.Mark().line) + 1;
      m.row_lines.push_back(line);
      const std::string key = mp.key_path("rows") + "[" + std::to_string(i) + "]";
      if (!r.IsSequence() || r.size() != m.torque_nm.size()) {
        mp.diagnostics().add(
            {m.file, key, line,
             r.IsSequence() ? std::to_string(r.size()) + " cells" : describe_node(r),
             std::to_string(m.torque_nm.size()) + " cells, one per torque"});
        continue;
      }
      for (std::size_t j = 0; j < r.size(); ++j) {
        const auto v = r[j].IsScalar() ? csv_cell_number(r[j].Scalar()) : std::nullopt;
        double x = v ? *v : std::nan("");
        if (!std::isfinite(x)) {
          mp.diagnostics().add({m.file, key + "[" + std::to_string(j) + "]", line,
                                describe_node(r[j]), "a finite number"});
          x = std::nan("");
        }
        m.cells.push_back(x);
      }
    }
  }
  m.ok = mp.diagnostics().items().size() == before;
  return m;
}

// The axes (strictly increasing; speeds from 0 to at least the top speed, torques covering both
// peak curves) and the cells (η in (0, 1], or losses >= 0 W) of a map read without problems.
bool check_map(const RawMap& m, bool efficiency, const core::MotorDef& motor, Diagnostics& diag,
               const std::string& key) {
  const std::size_t before = diag.items().size();
  auto tell = [&](int line, const std::string& found, const std::string& allowed) {
    diag.add({m.file, key, line, found, allowed});
  };
  if (m.speed_rpm.size() < 2 || m.torque_nm.size() < 2) {
    tell(m.axis_line,
         fmt::format("{} speeds and {} torques", m.speed_rpm.size(), m.torque_nm.size()),
         "at least 2 speeds and 2 torques");
    return false;
  }
  const std::size_t bs = not_increasing_at(m.speed_rpm), bt = not_increasing_at(m.torque_nm);
  if (bs < m.speed_rpm.size())
    tell(m.row_lines.size() > bs ? m.row_lines[bs] : m.axis_line,
         fmt::format("speed {} rpm (not above the one before)",
                     core::format_number(m.speed_rpm[bs])),
         "speeds strictly increasing");
  if (bt < m.torque_nm.size())
    tell(m.axis_line,
         fmt::format("torque {} N·m (not above the one before)",
                     core::format_number(m.torque_nm[bt])),
         "torques strictly increasing");
  const double top = core::radps_to_rpm(motor.max_speed_radps);
  if (m.speed_rpm.empty() || m.speed_rpm.front() != 0.0 || m.speed_rpm.back() < top * (1 - 1e-9))
    tell(m.axis_line,
         fmt::format("speeds from {} to {} rpm",
                     core::format_number(m.speed_rpm.empty() ? 0 : m.speed_rpm.front()),
                     core::format_number(m.speed_rpm.empty() ? 0 : m.speed_rpm.back())),
         "speeds from 0 to at least max_speed_rpm = " + core::format_number(top));
  auto peak = [](const core::TorqueCurve& c) {
    return c.torque_nm.empty() ? 0.0 : *std::max_element(c.torque_nm.begin(), c.torque_nm.end());
  };
  const double t_mot = peak(motor.ratings.peak_motoring),
               t_gen = peak(motor.ratings.peak_generating);
  if (!m.torque_nm.empty() &&
      (m.torque_nm.back() < t_mot * (1 - 1e-9) || m.torque_nm.front() > -t_gen * (1 - 1e-9)))
    tell(m.axis_line,
         fmt::format("torques from {} to {} N·m", core::format_number(m.torque_nm.front()),
                     core::format_number(m.torque_nm.back())),
         fmt::format("torques from at most -{} (the generating peak) to at least {} N·m (the "
                     "motoring peak)",
                     core::format_number(t_gen), core::format_number(t_mot)));
  int bad = 0;
  const std::size_t nt = m.torque_nm.size();
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const double x = m.cells[c];
    if (efficiency ? (x > 0.0 && x <= 1.0) : x >= 0.0) continue;
    if (++bad <= kMaxCellProblems)
      tell(m.row_lines[c / nt],
           fmt::format("{} at {} rpm, {} N·m", core::format_number(x),
                       core::format_number(m.speed_rpm[c / nt]),
                       core::format_number(m.torque_nm[c % nt])),
           efficiency ? "an efficiency in (0, 1]" : "a loss >= 0 W");
  }
  if (bad > kMaxCellProblems)
    tell(m.row_lines.back(), fmt::format("{} more cells out of range", bad - kMaxCellProblems),
         "a map without them");
  return diag.items().size() == before;
}

// `map:` into the motor's loss grid (docs/motors.md, "The map").
RawMap read_map(MapReader& ds, const fs::path& dir, core::MotorDef& motor, bool& efficiency) {
  MapReader mp = ds.map("map", true);
  const std::string values = mp.string("values", std::nullopt, {"efficiency", "loss_w"});
  efficiency = values == "efficiency";
  motor.loss.map_includes_inverter = mp.boolean("includes_inverter");
  RawMap raw;
  if (mp.has("file")) {
    for (const char* k : {"speed_rpm", "torque_nm", "rows"})
      if (mp.has(k))
        add(mp, k, "both file and an inline map", "file, or speed_rpm, torque_nm and rows");
    const std::string f = mp.string("file");
    if (!f.empty())
      raw = read_map_csv(fs::path(f).is_absolute() ? fs::path(f) : dir / f, mp.diagnostics());
  } else if (mp.valid() && ds.has("map")) {
    raw = read_map_inline(mp);
  }
  mp.finish();
  if (!raw.ok || values.empty() || motor.ratings.peak_motoring.empty() ||
      motor.ratings.peak_generating.empty())
    return RawMap{};
  raw.ok = check_map(raw, efficiency, motor, mp.diagnostics(), mp.key_path(""));
  return raw;
}

// `copper:` (docs/motors.md, "Copper share"): phase resistance and torque constant, or a copper
// loss CSV on the map's grid; absent: the stall row's losses (at the same torque).
void read_copper(MapReader& ds, const fs::path& dir, const RawMap& map, core::MotorDef& motor,
                 std::vector<double>& copper, std::vector<fs::path>& files) {
  core::MotorLossDef& loss = motor.loss;
  if (!ds.has("copper")) {
    copper.clear();
    return;
  }
  MapReader c = ds.map("copper");
  loss.copper_reference_c = c.number("reference_c", Range::closed(-60.0, 300.0));
  const bool resistance = c.has("phase_resistance_ohm") || c.has("torque_constant_nmpa");
  if (resistance == c.has("loss_file")) {
    add(c, "",
        resistance ? "both phase_resistance_ohm/torque_constant_nmpa and loss_file"
                   : "neither phase_resistance_ohm with torque_constant_nmpa nor loss_file",
        "phase_resistance_ohm and torque_constant_nmpa, or loss_file");
  } else if (resistance) {
    loss.phase_resistance_ohm = c.number("phase_resistance_ohm", Range::positive());
    loss.torque_constant_nmpa = c.number("torque_constant_nmpa", Range::positive());
    loss.k_c =
        3.0 * loss.phase_resistance_ohm / (loss.torque_constant_nmpa * loss.torque_constant_nmpa);
  } else {
    const std::string f = c.string("loss_file");
    RawMap cu;
    if (!f.empty())
      cu = read_map_csv(fs::path(f).is_absolute() ? fs::path(f) : dir / f, c.diagnostics());
    if (cu.ok) files.push_back(cu.file);
    if (cu.ok && map.ok) {
      if (cu.speed_rpm != map.speed_rpm || cu.torque_nm != map.torque_nm)
        c.diagnostics().add({cu.file, c.key_path("loss_file"), 1, "axes other than the map's",
                             "the speeds and torques of the map, in the same order"});
      else if (check_map(cu, false, motor, c.diagnostics(), c.key_path("loss_file")))
        copper = cu.cells;
    }
  }
  c.finish();
}

// `thermal:` through the vehicle's cooling table (the same ranges and words): the four
// network keys required, winding_limit_c and derate_start_c optional.
std::optional<core::CoolingDef> read_thermal(MapReader& ds) {
  if (!ds.has("thermal")) return std::nullopt;
  MapReader t = ds.map("thermal");
  core::ParamTable<core::CoolingDef> table;
  for (auto p : core::cooling_params()) {
    const std::string k = p.key;
    if (k == "winding_limit_c" || k == "derate_start_c" || k == "winding_capacity_jpk" ||
        k == "stator_capacity_jpk" || k == "r_winding_stator_kpw" || k == "r_stator_coolant_kpw") {
      p.required = k != "winding_limit_c" && k != "derate_start_c";
      table.push_back(p);
    }
  }
  core::CoolingDef def;
  def.winding_model = true;
  read_fields(t, table, def);
  t.finish();
  return def;
}

// Max torque, power and speed of the motoring peak curve: max T, max T·ω (T linear between
// points, so T·ω is a parabola on each segment), the top speed.
void envelope_figures(core::MotorDef& m) {
  const core::TorqueCurve& c = m.ratings.peak_motoring;
  double t_max = 0.0, p_max = 0.0;
  for (std::size_t k = 0; k < c.torque_nm.size(); ++k) {
    t_max = std::max(t_max, c.torque_nm[k]);
    p_max = std::max(p_max, c.torque_nm[k] * c.speed_radps[k]);
    if (k + 1 == c.torque_nm.size()) break;
    const double w0 = c.speed_radps[k], w1 = c.speed_radps[k + 1];
    const double b = (c.torque_nm[k + 1] - c.torque_nm[k]) / (w1 - w0);
    const double a = c.torque_nm[k] - b * w0;  // T = a + b ω, P = a ω + b ω²
    if (b < 0.0) {
      const double w = -a / (2.0 * b);
      if (w > w0 && w < w1) p_max = std::max(p_max, a * w + b * w * w);
    }
  }
  m.max_torque_nm = t_max;
  m.max_power_w = p_max;
}

}  // namespace

MotorDatasheet read_motor_datasheet(const fs::path& file, Diagnostics& diag) {
  MotorDatasheet d;
  const std::size_t before = diag.items().size();
  YamlFile doc = load_yaml_file(file, diag);
  if (diag.items().size() != before) return d;
  if (!doc.root.IsMap()) {
    diag.add(
        {doc.name, "", 0,
         doc.root.IsDefined() && !doc.root.IsNull() ? describe_node(doc.root) : "an empty file",
         "a motor datasheet mapping (docs/motors.md)"});
    return d;
  }
  MapReader ds(doc.root, doc.name, "", diag);
  ds.string("format", std::nullopt, {"iwdsim-motor-1"});
  d.name = ds.string("name");
  d.source = ds.string("source");
  core::MotorDef& m = d.motor;
  // Absent: the source states no voltage; 0 = unknown, the curves are not voltage-scaled.
  m.ratings.data_voltage_v = ds.number("data_voltage_v", Range::open_closed(0.0, 5000.0), 0.0);
  const double top_rpm = ds.number("max_speed_rpm", Range::open_closed(0.0, 100000.0));
  m.max_speed_radps = core::kFromRpm.to_si(top_rpm);
  d.has_rotor_inertia = ds.has("rotor_inertia_kgm2");
  if (d.has_rotor_inertia)
    m.rotor_inertia_kgm2 = ds.number("rotor_inertia_kgm2", Range::positive());
  d.mass_kg = ds.number("mass_kg", Range::positive(), 0.0);
  d.mass_includes_inverter = ds.boolean("mass_includes_inverter", false);
  const bool top_ok = std::isfinite(top_rpm);
  {
    MapReader p = ds.map("peak_torque", true);
    if (p.valid() && ds.has("peak_torque") && top_ok) {
      const std::vector<double> rpm = read_speeds(p, top_rpm, true);
      const std::size_t n = p.diagnostics().items().size();
      core::TorqueCurve mot = read_curve(p, "motoring_nm", rpm);
      core::TorqueCurve gen = read_curve(p, "generating_nm", rpm);
      if (p.diagnostics().items().size() == n) {
        m.ratings.peak_motoring = mot;
        m.ratings.peak_generating = gen;
      }
    }
    p.finish();
  }
  {
    MapReader c = ds.map("continuous_torque");  // optional: absent = no S1 rating
    if (c.valid() && ds.has("continuous_torque") && top_ok)
      m.ratings.continuous = read_curve(c, "torque_nm", read_speeds(c, top_rpm, false));
    c.finish();
  }
  const YAML::Node st = ds.node("short_time");
  if (st.IsDefined() && !st.IsNull()) {
    if (!st.IsSequence()) add(ds, "short_time", describe_node(st), "a list of short-time curves");
    for (std::size_t i = 0; st.IsSequence() && i < st.size(); ++i) {
      MapReader s(st[i], doc.name, "short_time[" + std::to_string(i) + "]", diag);
      core::ShortTimeCurve c;
      c.kind = s.string("kind", std::nullopt, {"peak_seconds", "s2"}) == "s2"
                   ? core::ShortTimeKind::kS2
                   : core::ShortTimeKind::kPeakSeconds;
      c.duration_s = s.number("duration_s", Range::open_closed(0.0, 86400.0));
      if (s.valid() && top_ok) c.curve = read_curve(s, "torque_nm", read_speeds(s, top_rpm, false));
      s.finish();
      m.ratings.short_time.push_back(c);
    }
  }
  bool efficiency = false;
  RawMap map = read_map(ds, doc.dir, m, efficiency);
  d.files.push_back(file);
  if (map.ok && map.file != doc.name) d.files.push_back(map.file);  // a CSV map
  std::vector<double> copper;
  read_copper(ds, doc.dir, map, m, copper, d.files);
  d.thermal = read_thermal(ds);
  ds.finish();
  if (diag.items().size() != before || !map.ok) return d;
  core::MotorLossDef& l = m.loss;
  for (double r : map.speed_rpm) l.grid_speed_radps.push_back(core::kFromRpm.to_si(r));
  l.grid_torque_nm = map.torque_nm;
  l.grid_loss_w = map.cells;
  if (efficiency)
    core::efficiency_grid_to_losses(l.grid_speed_radps, l.grid_torque_nm, l.grid_loss_w, copper);
  if (!ds.has("copper")) {
    // No copper share given: the stall row's losses at the same torque (docs/motors.md).
    const std::size_t nt = l.grid_torque_nm.size();
    copper.resize(l.grid_loss_w.size());
    for (std::size_t c = 0; c < copper.size(); ++c) copper[c] = l.grid_loss_w[c % nt];
  }
  l.grid_copper_w = copper;
  envelope_figures(m);
  return d;
}

}  // namespace iwdsim::io
