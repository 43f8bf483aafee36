// `iwdsim check FILE.yaml` validates a vehicle, road or scenario file; `iwdsim check --list
// [vehicle|road|driver]` prints the keys of the parameter tables: key path, unit, default,
// allowed range and doc (docs/interface.md).
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "campaign/sizing.hpp"
#include "cli/commands.hpp"
#include "core/param_table.hpp"
#include "core/vehicle_params.hpp"
#include "driver/auto_driver.hpp"
#include "driver/trace_driver.hpp"
#include "io/yaml_reader.hpp"
#ifdef IWDSIM_WINDOW
#include "input/input_map.hpp"
#endif
#include "io/diagnostics.hpp"
#include "io/scenario.hpp"
#include "road/road_def.hpp"

namespace iwdsim::cli {

namespace {

struct CheckArgs {
  std::string file;
  std::string list;  // "" unless --list was given
};

// Width on a terminal: code points (every unit and doc here is one column per code point).
std::size_t columns(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

void print_table(const std::string& title, const std::vector<core::ParamInfo>& rows) {
  std::vector<core::ParamInfo> all{{"key", "unit", "default", "allowed", "doc"}};
  all.insert(all.end(), rows.begin(), rows.end());
  std::size_t w[4] = {0, 0, 0, 0};
  for (const auto& r : all) {
    w[0] = std::max(w[0], columns(r.key_path));
    w[1] = std::max(w[1], columns(r.unit));
    w[2] = std::max(w[2], columns(r.default_value));
    w[3] = std::max(w[3], columns(r.allowed));
  }
  auto pad = [](const std::string& s, std::size_t width) {
    return s + std::string(width - columns(s) + 2, ' ');
  };
  fmt::print("# {}\n", title);
  for (const auto& r : all)
    fmt::print("{}{}{}{}{}\n", pad(r.key_path, w[0]), pad(r.unit, w[1]), pad(r.default_value, w[2]),
               pad(r.allowed, w[3]), r.doc);
}

int list_params(const std::string& what) {
  bool first = true;
  auto table = [&](const char* name, const std::string& title,
                   const std::vector<core::ParamInfo>& rows) {
    if (what != "all" && what != name) return;
    if (!first) fmt::print("\n");
    first = false;
    print_table(title, rows);
  };
  table("vehicle",
        "vehicle file keys (also a scenario's vehicle: mapping); numbers in the unit shown",
        core::vehicle_param_list());
  table("road", "road file keys (also a scenario's route: { road: { ... } })",
        road::road_param_list());
  table("driver",
        "scenario driver: keys of type auto; defaults novice / average / expert where they "
        "differ",
        driver::auto_driver_param_list());
  table("driver", "scenario driver: keys of type trace (docs/model.md §7.1)",
        driver::trace_driver_param_list());
  return kExitOk;
}

/// A campaign plan (docs/campaigns.md §1) has `seeds:`; a sizing plan (docs/sizing.md) also
/// `targets:`. 0: neither, 1: campaign, 2: sizing.
int plan_kind(const std::string& file) {
  io::Diagnostics diag;
  const io::YamlFile doc = io::load_yaml_file(file, diag);
  if (!diag.empty() || !doc.root.IsMap() || !doc.root["seeds"]) return 0;
  return doc.root["targets"] || doc.root["free"] ? 2 : 1;
}

int do_check(const CheckArgs& a) {
  if (!a.list.empty()) {
    list_params(a.list);
    if (a.file.empty()) return kExitOk;
    fmt::print("\n");
  }
  if (a.file.empty()) {
    io::Diagnostics diag;
    diag.add({"check", "", 0, "no file and no --list", "iwdsim check FILE.yaml, or --list"});
    diag.throw_if_any();
  }
  if (plan_kind(a.file) == 2) {
    const campaign::SizingPlan p = campaign::load_sizing_plan(a.file);
    fmt::print("{}: ok (sizing plan: {} free variable{}, {} target{}, {} routes)\n", a.file,
               p.swept ? 2 : 1, p.swept ? "s" : "", p.targets.size(),
               p.targets.size() == 1 ? "" : "s", p.routes.routes_per_point());
    return kExitOk;
  }
  if (plan_kind(a.file) == 1) {
    const campaign::Plan p = campaign::load_plan(a.file);
    fmt::print("{}: ok (campaign plan: {} design points × {} routes = {} jobs, {} handling maps)\n",
               a.file, p.points.size(), p.routes_per_point(), p.jobs(), p.handling_maps);
    return kExitOk;
  }
  const std::string what = io::check_file(a.file);
#ifdef IWDSIM_WINDOW
  // A person's scenario may name an input map, which `iwdsim drive` reads before its window
  // opens; io knows nothing of input maps, so check reads it here, to accept what drive accepts.
  if (what.rfind("scenario:", 0) == 0) {
    const io::Scenario s = io::load_scenario(a.file, {});
    if (s.driver.type == sim::DriverKind::kHuman && !s.driver.human_input_map.empty())
      input::load_input_map(s.driver.human_input_map);
  }
#endif
  fmt::print("{}: ok ({})\n", a.file, what);
  return kExitOk;
}

}  // namespace

void register_check(CLI::App& app, int& status) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* c = app.add_subcommand(
      "check", "Validate a vehicle, road or scenario file, or list the keys they may hold");
  c->add_option("file", args->file, "Vehicle, road or scenario YAML file");
  c->add_option("--list", args->list,
                "Keys to list: vehicle, road or driver (all when not given), each with its key "
                "path, unit, default, allowed range and doc")
      ->expected(0, 1)
      ->default_str("all")
      ->check(CLI::IsMember({"vehicle", "road", "driver", "all"}));
  c->callback([args, &status] { status = guarded([&] { return do_check(*args); }); });
}

}  // namespace iwdsim::cli
