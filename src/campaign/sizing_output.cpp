// The output files of sizing (docs/sizing.md "Outputs"): sizing.json, sizing.csv, the summary
// on stdout, and the guard of the result folder.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "campaign/sizing.hpp"
#include "campaign/sizing_internal.hpp"
#include "io/csv.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

using namespace sizing_detail;

namespace {

/// "target 1 (max_motor_outlet_c p95 <= 65)".
std::string target_name(const SizingPlan& plan, std::size_t t) {
  return fmt::format("target {} ({})", t + 1, plan.targets[t].describe());
}

/// "60 kg, 21.3 kW rated (S1)" of a catalogue's datasheet ("no mass", "no S1 rating" where none).
std::string datasheet_figures(const CatalogueEntry& e) {
  return fmt::format("{}, {}",
                     std::isfinite(e.mass_kg) ? num(e.mass_kg) + " kg" : std::string("no mass"),
                     std::isfinite(e.rated_power_kw) ? num(e.rated_power_kw) + " kW rated (S1)"
                                                     : std::string("no S1 rating"));
}

/// "../motors/honda-pm49.yaml (Honda …): 60 kg, 21.3 kW rated (S1)".
std::string datasheet_text(const CatalogueEntry& e) {
  return fmt::format("{} ({}): {}", e.path, e.name, datasheet_figures(e));
}

std::string with_prefix(const SizingPlan& plan, const SizingCase& c, const std::string& w) {
  return c.swept_value ? fmt::format("{} = {}: {}", plan.swept->key, *c.swept_value, w) : w;
}

/// A catalogue's datasheet in sizing.json: {path, name, mass_kg, mass_includes_inverter,
/// rated_power_kw}.
nlohmann::ordered_json datasheet_json(const CatalogueEntry& e) {
  return {{"path", e.path},
          {"name", e.name},
          {"mass_kg", ojnum(e.mass_kg)},
          {"mass_includes_inverter", e.mass_includes_inverter},
          {"rated_power_kw", ojnum(e.rated_power_kw)}};
}

const CatalogueEntry& entry_of(const FreeVariable& f, double x) {
  return f.catalogue.at(static_cast<std::size_t>(x));
}

/// A candidate of the minimised variable in sizing.json: its number, or a datasheet's path.
nlohmann::ordered_json candidate_json(const FreeVariable& f, double x) {
  if (f.is_catalogue()) return entry_of(f, x).path;
  return ojnum(x);
}

/// One case of sizing.json (docs/sizing.md "Outputs", "Each case"); its warnings, prefixed, go
/// to `warnings` too.
nlohmann::ordered_json case_json(const SizingPlan& plan, const SizingCase& c,
                                 nlohmann::ordered_json& warnings) {
  const auto& defs = figure_defs();
  const FreeVariable& f = plan.minimised;
  nlohmann::ordered_json evals = nlohmann::ordered_json::array();
  for (const Evaluation& e : c.evaluations) {
    nlohmann::ordered_json tv = nlohmann::ordered_json::array();
    for (std::size_t t = 0; t < plan.targets.size(); ++t)
      tv.push_back({{"value", ojnum(e.values[t])}, {"met", e.met[t] != 0}});
    nlohmann::ordered_json ej = nlohmann::ordered_json::object();
    if (f.is_catalogue()) {
      ej["datasheet"] = entry_of(f, e.x).path;
      ej["mass_kg"] = ojnum(entry_of(f, e.x).mass_kg);
      ej["rated_power_kw"] = ojnum(entry_of(f, e.x).rated_power_kw);
    } else {
      ej["x"] = e.x;
    }
    ej["stage"] = e.stage;
    ej["failed_jobs"] = e.failed;
    ej["targets"] = tv;
    ej["met"] = e.all_met;
    evals.push_back(ej);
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
    best.push_back({{"target", t + 1},
                    {"met_somewhere", c.best[t].met_somewhere},
                    {"best", ojnum(c.best[t].value)},
                    {"at", std::isfinite(c.best[t].value) ? candidate_json(f, c.best[t].x)
                                                          : nlohmann::ordered_json()}});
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
  j["answer"] = c.met ? candidate_json(f, c.answer) : nlohmann::ordered_json();
  j["below"] = c.below ? candidate_json(f, *c.below) : nlohmann::ordered_json();
  j["targets_at_answer"] = targets_at;
  j["binding"] = binding;
  j["targets_best"] = best;
  j["figures_at_answer"] = at_answer;
  j["evaluations"] = evals;
  j["warnings"] = cw;
  return j;
}

}  // namespace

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
  for (const SizingCase& c : s.cases) cases.push_back(case_json(plan, c, warnings));
  nlohmann::ordered_json swept = nlohmann::ordered_json();
  if (plan.swept) swept = {{"key", plan.swept->key}, {"values", plan.swept->values}};
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  for (const auto& d : defs) labels[d.column] = d.label;
  nlohmann::ordered_json minimised = {
      {"key", f.key}, {"min", f.min}, {"max", f.max}, {"tolerance", f.tolerance}};
  if (f.is_catalogue()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const auto& e : f.catalogue) list.push_back(datasheet_json(e));
    minimised = {{"key", f.key},
                 {"order", f.order == CatalogueOrder::mass ? "mass" : "rated_power"},
                 {"catalogue", list}};
  }
  nlohmann::ordered_json j = {
      {"format", "iwdsim-sizing"},
      {"format_version", 1},
      {"plan", fs::path(plan.routes.file).filename().string()},
      {"plan_hash", plan.routes.hash},
      {"scenario", plan.routes.scenario_path.filename().string()},
      {"seeds", plan.routes.seeds},
      {"roads", plan.routes.roads},
      {"minimised", minimised},
      {"swept", swept},
      {"targets", targets},
      {"met", s.met},
      {"smallest",
       s.smallest
           ? nlohmann::ordered_json{{"swept_value", *s.cases[*s.smallest].swept_value},
                                    {"answer", candidate_json(f, s.cases[*s.smallest].answer)}}
           : nlohmann::ordered_json()},
      {"jobs", s.jobs},
      {"figures", labels},
      {"cases", cases},
      {"warnings", warnings}};
  if (f.is_catalogue()) {
    // The datasheet chosen: the case's answer, or with a swept variable the met case's first in
    // the catalogue's order (the first swept value of equal ones); null when none is met.
    const SizingCase* c = plan.swept ? (s.smallest ? &s.cases[*s.smallest] : nullptr)
                                     : (s.cases.front().met ? &s.cases.front() : nullptr);
    nlohmann::ordered_json chosen = nlohmann::ordered_json();
    if (c) {
      chosen = datasheet_json(entry_of(f, c->answer));
      chosen["swept_key"] =
          plan.swept ? nlohmann::ordered_json(plan.swept->key) : nlohmann::ordered_json();
      chosen["swept_value"] =
          c->swept_value ? nlohmann::ordered_json(*c->swept_value) : nlohmann::ordered_json();
    }
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      out[it.key()] = it.value();
      if (it.key() == "smallest") out["chosen"] = chosen;
    }
    j = out;
  }
  return j.dump(1) + "\n";
}

std::string sizing_csv(const SizingPlan& plan, const Sizing& s) {
  const FreeVariable& f = plan.minimised;
  std::string h = "evaluation,";
  if (plan.swept) h += plan.swept->key + ",";
  h += "stage," + f.key + (f.is_catalogue() ? ",mass_kg,rated_power_kw" : "") + ",jobs,failed_jobs";
  for (std::size_t t = 0; t < plan.targets.size(); ++t)
    h += fmt::format(",target{0}_{1}_{2},target{0}_met", t + 1, plan.targets[t].figure,
                     statistic_column(plan.targets[t]));
  std::string out = h + ",met\n";
  std::size_t n = 0;
  for (const SizingCase& c : s.cases)
    for (const Evaluation& e : c.evaluations) {
      std::string row = fmt::format("{},", n++);
      if (plan.swept) row += *c.swept_value + ",";
      const std::string x = f.is_catalogue()
                                ? fmt::format("{},{},{}", io::csv_field(entry_of(f, e.x).path),
                                              csv_num(entry_of(f, e.x).mass_kg),
                                              csv_num(entry_of(f, e.x).rated_power_kw))
                                : num(e.x);
      row += fmt::format("{},{},{},{}", e.stage, x,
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
  if (f.is_catalogue()) {
    o += fmt::format("  catalogue      {}: {} datasheet{} in order of {}\n", f.key,
                     f.catalogue.size(), f.catalogue.size() == 1 ? "" : "s",
                     f.order == CatalogueOrder::mass ? "mass" : "rated power");
    for (std::size_t k = 0; k < f.catalogue.size(); ++k)
      o += fmt::format("                 {}. {}\n", k + 1, datasheet_text(f.catalogue[k]));
  } else {
    o += fmt::format("  minimised      {} in [{}, {}], tolerance {}\n", f.key, num(f.min),
                     num(f.max), num(f.tolerance));
  }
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
      o += head + fmt::format("{} = {}", f.key, value_text(f, c.answer));
      if (f.is_catalogue())
        o += fmt::format(" ({})",
                         datasheet_figures(f.catalogue[static_cast<std::size_t>(c.answer)]));
      if (c.below) {
        o += fmt::format(" (met; at {} it fails:", value_text(f, *c.below));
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
        o += f.is_catalogue() ? " (met; the first of the catalogue: every target is met there)\n"
                              : " (met; the lower bound: every target is met there)\n";
      }
      const Evaluation& a = c.evaluations[c.answer_index];
      for (std::size_t t = 0; t < plan.targets.size(); ++t)
        o += fmt::format("{}{}: {}\n", indent, target_name(plan, t), csv_num(a.values[t]));
    } else {
      o +=
          head + (f.is_catalogue()
                      ? fmt::format(
                            "none: no {} of the catalogue meets every target (met: false)\n", f.key)
                      : fmt::format("none: no {} in [{}, {}] meets every target (met: false)\n",
                                    f.key, num(f.min), num(f.max)));
      for (std::size_t t = 0; t < plan.targets.size(); ++t) {
        const TargetBest& b = c.best[t];
        o += fmt::format(
            "{}{}: {}; best {}{}\n", indent, target_name(plan, t),
            b.met_somewhere ? "met at some candidates" : "met nowhere", csv_num(b.value),
            std::isfinite(b.value) ? fmt::format(" at {} = {}", f.key, value_text(f, b.x))
                                   : std::string(" (no value)"));
      }
    }
  }
  if (s.smallest && f.is_catalogue()) {
    const SizingCase& c = s.cases[*s.smallest];
    o += fmt::format("  chosen         {} = {} ({}) at {} = {}\n", f.key, value_text(f, c.answer),
                     datasheet_figures(f.catalogue[static_cast<std::size_t>(c.answer)]),
                     plan.swept->key, *c.swept_value);
  } else if (s.smallest) {
    o += fmt::format("  smallest       {} = {} at {} = {}\n", f.key,
                     num(s.cases[*s.smallest].answer), plan.swept->key,
                     *s.cases[*s.smallest].swept_value);
  }
  const std::string design =
      f.is_catalogue() ? "datasheet of the catalogue" : "design within the bounds";
  if (!s.met)
    o += fmt::format("  met            false: {}\n",
                     plan.swept ? "at some swept values no " + design + " meets every target"
                                : "no " + design + " meets every target");
  return o;
}

namespace {

/// The `command` of `dir`'s manifest.json; "" with `why` set when there is none to read (no
/// manifest, not a regular file, not a JSON object with a text `command`).
std::string manifest_command(const fs::path& dir, std::string& why) {
  const fs::path file = dir / "manifest.json";
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (!fs::exists(st)) {
    why = "a folder that iwdsim size did not write (no manifest.json of it)";
    return "";
  }
  if (!fs::is_regular_file(st)) {
    why = "a folder whose manifest.json is not a regular file";
    return "";
  }
  std::ifstream in(file, std::ios::binary);
  try {
    const nlohmann::json m = nlohmann::json::parse(in);
    if (m.is_object() && m.contains("command") && m["command"].is_string())
      return m["command"].get<std::string>();
    why = "a folder whose manifest.json is damaged (no text \"command\")";
  } catch (const std::exception&) {
    why = "a folder whose manifest.json is damaged (not JSON)";
  }
  return "";
}

}  // namespace

void check_sizing_dir(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || fs::is_empty(dir, ec)) return;
  std::string why;
  const std::string command = manifest_command(dir, why);
  if (command == "size") return;
  io::Diagnostics d;
  d.add({dir.string(), "", 0,
         command.empty() ? why
                         : fmt::format("the result of `iwdsim {}`, not of iwdsim size", command),
         "an absent or empty folder, or an earlier iwdsim size result; hint: name a new folder "
         "with -o (a sizing replaces the whole folder it writes)"});
  throw io::InputError(d);
}

}  // namespace iwdsim::campaign
