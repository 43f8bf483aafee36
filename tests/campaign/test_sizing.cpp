// Sizing (docs/sizing.md): the search against an independent brute-force sweep, an unmeetable
// target, malformed plans, the output folder, and the motor scale. Short routes (200 m, 2
// seeds) keep it fast; the statistic that is sized, p95 of the peak motor-outlet temperature,
// falls with the coolant flow over 10–30 l/min on them (the sweep below prints it).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "campaign/plan.hpp"
#include "campaign/sizing.hpp"
#include "campaign/stats.hpp"
#include "io/diagnostics.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const std::string kScenario = std::string(IWDSIM_SOURCE_DIR) + "/scenarios/paper-8x8-soil.yaml";
/// The routes of every plan here: two seeds of 200 m of the paper's soil road.
const std::string kRoutes = "scenario: " + kScenario +
                            "\n"
                            "seeds: 1..2\n"
                            "set: { stop.distance_m: 200, route.length_m: 200 }\n";
/// A threshold inside the range of the p95 of max_motor_outlet_c over flows 10–30 l/min on
/// those routes (52.8 °C at 10, 48.9 °C at 30: the sweep prints them).
constexpr double kLimitC = 50.5;
/// The distance the fault-injection plan's target asks for in its 2 s [m]: met inside its
/// motor-scale bounds, not at the lower one.
constexpr double kFaultDistanceM = 3.0;
constexpr double kMinFlow = 10, kMaxFlow = 30, kTolerance = 0.5, kSweepStep = 0.5;

std::size_t column(const std::string& name) {
  const auto& defs = campaign::figure_defs();
  for (std::size_t i = 0; i < defs.size(); ++i)
    if (name == defs[i].column) return i;
  ADD_FAILURE() << "no figure " << name;
  return 0;
}

fs::path write_plan(const std::string& name, const std::string& text) {
  const fs::path dir = test::scratch("sizing-" + name);
  const fs::path p = dir / "plan.yaml";
  test::write_text(p, text);
  return p;
}

std::string coolant_plan(const std::string& monotone) {
  return kRoutes + fmt::format(
                       "free:\n"
                       "  - key: vehicle.cooling.flow_lpm\n"
                       "    min: {}\n"
                       "    max: {}\n"
                       "    tolerance: {}\n"
                       "targets:\n"
                       "  - figure: max_motor_outlet_c\n"
                       "    statistic: p95\n"
                       "    at_most: {}\n"
                       "    monotone: {}\n",
                       kMinFlow, kMaxFlow, kTolerance, kLimitC, monotone);
}

/// The brute-force sweep: a campaign plan whose grid is every kSweepStep from kMinFlow to
/// kMaxFlow on the same routes, run with run_jobs, and p95 of max_motor_outlet_c at each point
/// summarised here from the job rows — none of the sizing code.
class SizingAgainstSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string values;
    for (double x = kMinFlow; x <= kMaxFlow + 1e-9; x += kSweepStep) {
      flows_.push_back(x);
      values += (values.empty() ? "" : ", ") + fmt::format("{}", x);
    }
    const fs::path file = write_plan("sweep", kRoutes +
                                                  "design:\n  grid:\n    "
                                                  "vehicle.cooling.flow_lpm: [" +
                                                  values + "]\n");
    const campaign::Plan plan = campaign::load_plan(file);
    ASSERT_EQ(plan.points.size(), flows_.size());
    std::vector<std::size_t> jobs(plan.jobs());
    std::iota(jobs.begin(), jobs.end(), std::size_t{0});
    const auto results = campaign::run_jobs(plan, jobs, 2, maps());
    const std::size_t per = plan.routes_per_point(), col = column("max_motor_outlet_c");
    for (std::size_t p = 0; p < plan.points.size(); ++p) {
      std::vector<double> v;
      for (std::size_t r = 0; r < per; ++r) v.push_back(results[p * per + r].figures[col]);
      std::sort(v.begin(), v.end());
      p95_.push_back(campaign::percentile_type7(v, 0.95));
      std::printf("sweep: flow %5.1f l/min  p95 max_motor_outlet_c %.6f °C\n", flows_[p],
                  p95_.back());
    }
  }
  static sim::HandlingMaps& maps() {
    static sim::HandlingMaps m;
    return m;
  }
  /// The smallest swept flow whose p95 meets the limit, by inspection.
  static double brute_force_answer() {
    for (std::size_t i = 0; i < flows_.size(); ++i)
      if (p95_[i] <= kLimitC) return flows_[i];
    return NAN;
  }
  static std::vector<double> flows_, p95_;
};

std::vector<double> SizingAgainstSweep::flows_, SizingAgainstSweep::p95_;

}  // namespace

TEST_F(SizingAgainstSweep, BisectionAnswerIsWithinToleranceOfTheBruteForceSweep) {
  // The statistic falls with the flow over the sweep (what the plan declares).
  for (std::size_t i = 1; i < p95_.size(); ++i) EXPECT_LT(p95_[i], p95_[i - 1]) << flows_[i];
  const double brute = brute_force_answer();
  ASSERT_TRUE(std::isfinite(brute)) << "the limit is met nowhere on the sweep";
  ASSERT_GT(brute, kMinFlow) << "the limit is met at the lower bound: nothing to search";

  const campaign::SizingPlan plan =
      campaign::load_sizing_plan(write_plan("bisection", coolant_plan("decreasing")));
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps());
  ASSERT_EQ(s.cases.size(), 1u);
  const campaign::SizingCase& c = s.cases[0];
  ASSERT_TRUE(c.met);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  std::size_t bisections = 0;
  for (const auto& e : c.evaluations) bisections += e.stage == "bisection";
  EXPECT_GT(bisections, 0u);
  // The true threshold x* lies in (brute − step, brute] and the answer in (x*, x* + tolerance].
  const double residual = c.answer - brute;
  std::printf("answer %.6f l/min, brute force %.6f l/min, residual %+.6f (bracket %.6f)\n",
              c.answer, brute, residual, c.answer - c.below.value_or(NAN));
  EXPECT_GT(residual, -kSweepStep);
  EXPECT_LE(residual, kTolerance);
  ASSERT_TRUE(c.below.has_value());
  EXPECT_LE(c.answer - *c.below, kTolerance);
  ASSERT_EQ(c.binding, std::vector<std::size_t>{0});

  // The statistic the sizing reports at its answer is that of the same jobs run again apart
  // (common random numbers, bit-reproducible jobs): residual 0.
  campaign::Plan again = plan.routes;
  again.points = {
      campaign::DesignPoint{{{"vehicle.cooling.flow_lpm", fmt::format("{}", c.answer)}}}};
  std::vector<std::size_t> jobs(again.jobs());
  std::iota(jobs.begin(), jobs.end(), std::size_t{0});
  std::vector<double> v;
  for (const auto& r : campaign::run_jobs(again, jobs, 2, maps()))
    v.push_back(r.figures[column("max_motor_outlet_c")]);
  std::sort(v.begin(), v.end());
  const double p95 = campaign::percentile_type7(v, 0.95);
  const double reported = c.evaluations[c.answer_index].values[0];
  std::printf("p95 at the answer: reported %.12f, run again %.12f, residual %.3g\n", reported, p95,
              reported - p95);
  EXPECT_EQ(reported, p95);
  EXPECT_LE(reported, kLimitC);
  // Every figure's summary at the answer: the ensemble as campaign.json's figures.
  const nlohmann::json j = nlohmann::json::parse(campaign::sizing_json(plan, s));
  const auto& at = j["cases"][0]["figures_at_answer"]["max_motor_outlet_c"];
  EXPECT_EQ(at["n"].get<int>(), 2);
  EXPECT_EQ(at["p95"].get<double>(), p95);
  EXPECT_EQ(j["cases"][0]["answer"].get<double>(), c.answer);
  EXPECT_TRUE(j["met"].get<bool>());
}

TEST(Sizing, MonotoneDeclaredWronglyIsWarnedAndSearchedOnRefinedGrids) {
  // Declared increasing, the temperature falls: a warning, and the search refines the grid
  // between the grid points around the first that meets the limit (9 points, 0.5 l/min apart).
  const campaign::SizingPlan plan =
      campaign::load_sizing_plan(write_plan("misdeclared", coolant_plan("increasing")));
  sim::HandlingMaps maps;
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps);
  const campaign::SizingCase& c = s.cases.at(0);
  ASSERT_TRUE(c.met);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings[0].find("declared increasing"), std::string::npos) << c.warnings[0];
  std::size_t refined = 0, bisections = 0;
  for (const auto& e : c.evaluations) {
    refined += e.stage == "refined";
    bisections += e.stage == "bisection";
    if (e.x < c.answer) {
      EXPECT_FALSE(e.all_met) << e.x;  // the smallest that meets it
    }
  }
  EXPECT_EQ(bisections, 0u);
  EXPECT_EQ(refined, 9u);
  ASSERT_TRUE(c.below.has_value());
  EXPECT_LE(c.answer - *c.below, kTolerance);
  // The limit is crossed between the answer and the candidate below it, run again apart.
  campaign::Plan again = plan.routes;
  for (double x : {*c.below, c.answer})
    again.points.push_back({{{"vehicle.cooling.flow_lpm", fmt::format("{}", x)}}});
  std::vector<std::size_t> jobs(again.jobs());
  std::iota(jobs.begin(), jobs.end(), std::size_t{0});
  const auto rows = campaign::run_jobs(again, jobs, 2, maps);
  const std::size_t per = again.routes_per_point(), col = column("max_motor_outlet_c");
  std::vector<double> p95;
  for (std::size_t p = 0; p < 2; ++p) {
    std::vector<double> v;
    for (std::size_t r = 0; r < per; ++r) v.push_back(rows[p * per + r].figures[col]);
    std::sort(v.begin(), v.end());
    p95.push_back(campaign::percentile_type7(v, 0.95));
  }
  std::printf("refined answer %.6f l/min: p95 %.6f °C there, %.6f °C at %.6f l/min (limit %g)\n",
              c.answer, p95[1], p95[0], *c.below, kLimitC);
  EXPECT_GT(p95[0], kLimitC);
  EXPECT_LE(p95[1], kLimitC);
}

TEST(Sizing, MotorScaleMultipliesTheBaseMotorsTorqueAndPower) {
  // Up to the base motor (scale 1) the start of every route asks for the full torque and the
  // soil carries it (the paper vehicle's wheels take about 1060 N·m there): the peak torque is
  // the scaled maximum, so the smallest scale with a peak of at least 700 N·m is 0.7.
  const fs::path file = write_plan("motor-scale", kRoutes +
                                                      "free:\n"
                                                      "  - key: motor_scale\n"
                                                      "    min: 0.5\n"
                                                      "    max: 1\n"
                                                      "    tolerance: 0.05\n"
                                                      "targets:\n"
                                                      "  - figure: peak_torque_nm\n"
                                                      "    statistic: max\n"
                                                      "    at_least: 700\n"
                                                      "    monotone: increasing\n");
  const campaign::SizingPlan plan = campaign::load_sizing_plan(file);
  EXPECT_EQ(plan.base_max_torque_nm, 1000.0);  // vehicles/paper-8x8.yaml, Table 1
  EXPECT_EQ(plan.base_max_power_kw, 62.5);
  const campaign::DesignPoint half = campaign::candidate(plan, 0.5, nullptr);
  ASSERT_EQ(half.values.size(), 2u);
  EXPECT_EQ(half.values[0],
            (std::pair<std::string, std::string>{"vehicle.motor.max_torque_nm", "500"}));
  EXPECT_EQ(half.values[1],
            (std::pair<std::string, std::string>{"vehicle.motor.max_power_kw", "31.25"}));
  sim::HandlingMaps maps;
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps);
  const campaign::SizingCase& c = s.cases.at(0);
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();
  const std::size_t torque = column("peak_torque_nm"), power = column("peak_power_kw");
  double above_torque = -1e300, above_power = -1e300, below_limit = 0;
  for (const auto& e : c.evaluations) {
    double peak = 0;
    for (std::size_t r = 0; r < e.figures[torque].size(); ++r) {
      // how far above its scaled maximum a motor went (<= 0 but for rounding)
      above_torque = std::max(above_torque, e.figures[torque][r] - e.x * 1000.0);
      above_power = std::max(above_power, e.figures[power][r] - e.x * 62.5);
      peak = std::max(peak, e.figures[torque][r]);
    }
    // how far below its scaled maximum the largest peak over the routes stayed
    below_limit = std::max(below_limit, e.x * 1000.0 - peak);
    std::printf("motor_scale %.6f: largest peak torque %.9f N·m\n", e.x, peak);
  }
  std::printf(
      "peak torque − scale·1000 N·m at most %.3g N·m; peak power − scale·62.5 kW at most "
      "%.3g kW; scale·1000 − largest peak torque at most %.3g N·m\n",
      above_torque, above_power, below_limit);
  EXPECT_LE(above_torque, 1e-9);
  EXPECT_LE(above_power, 1e-13);  // measured 7.1e-15 kW (torque: exactly 0)
  EXPECT_LE(below_limit, 1e-9);
  ASSERT_TRUE(c.met);
  const double residual = c.answer - 0.7;
  std::printf("answer %.6f, threshold 0.7, residual %+.6f\n", c.answer, residual);
  EXPECT_GT(residual, 0.0);
  EXPECT_LE(residual, 0.05);
  EXPECT_LT(c.below.value_or(1), 0.7);
}

TEST(Sizing, UnmeetableTargetIsReportedWithTheBestValueAndExitsZero) {
  // The coolant starts at the ambient 40 °C and only warms: p95 of its peak <= 40 °C is met
  // by no flow.
  const std::string plan_text =
      kRoutes +
      "free:\n"
      "  - { key: vehicle.cooling.flow_lpm, min: 10, max: 30, tolerance: 0.5 }\n"
      "targets:\n"
      "  - { figure: max_motor_outlet_c, statistic: p95, at_most: 40, monotone: decreasing }\n";
  const fs::path file = write_plan("unmeetable", plan_text);
  const fs::path dir = file.parent_path();
  const fs::path out = dir / "out";
  const test::CliResult r =
      test::iwdsim("size '" + file.string() + "' -o '" + out.string() + "' -j 2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("met: false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("met nowhere"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out / "sizing.json"));
  EXPECT_FALSE(j["met"].get<bool>());
  const auto& c = j["cases"][0];
  EXPECT_FALSE(c["met"].get<bool>());
  EXPECT_TRUE(c["answer"].is_null());
  EXPECT_TRUE(c["figures_at_answer"].is_null());
  // The best value is the lowest statistic of any candidate, where it was (the largest flow).
  double best = 1e300, at = 0;
  for (const auto& e : c["evaluations"]) {
    const double v = e["targets"][0]["value"].get<double>();
    EXPECT_FALSE(e["met"].get<bool>());
    if (v < best) {
      best = v;
      at = e["x"].get<double>();
    }
  }
  const auto& b = c["targets_best"][0];
  EXPECT_FALSE(b["met_somewhere"].get<bool>());
  EXPECT_EQ(b["best"].get<double>(), best);
  EXPECT_EQ(b["at"].get<double>(), at);
  EXPECT_EQ(at, 30.0);
  EXPECT_GT(best, 40.0);
  EXPECT_NE(r.out.find(fmt::format("best {} at vehicle.cooling.flow_lpm = 30", best)),
            std::string::npos)
      << r.out;
  // sizing.csv: one row per candidate.
  const std::string csv = test::read_text(out / "sizing.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
            c["evaluations"].size() + 1);

  // Run again into the same folder: an earlier sizing is replaced, with the same bytes.
  const std::string first = test::read_text(out / "sizing.json");
  const test::CliResult again =
      test::iwdsim("size '" + file.string() + "' -o '" + out.string() + "' -j 1", dir);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::read_text(out / "sizing.json"), first);
}

TEST(Sizing, FolderNotWrittenByIwdsimSizeIsRefusedBeforeAnyJob) {
  const fs::path file = write_plan("folder", coolant_plan("decreasing"));
  const fs::path dir = file.parent_path();
  // A user's folder, and the result of another command.
  test::write_text(dir / "mine" / "notes.txt", "mine\n");
  test::write_text(dir / "run" / "manifest.json",
                   R"({"format": "iwdsim-result", "format_version": 1, "command": "run", )"
                   R"("files": {}})");
  for (const char* name : {"mine", "run"}) {
    const test::CliResult r =
        test::iwdsim("size '" + file.string() + "' -o '" + (dir / name).string() + "'", dir);
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find("error: " + (dir / name).string() + ": found"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_EQ(test::read_text(dir / "mine" / "notes.txt"), "mine\n");
  EXPECT_NE(test::read_text(dir / "run" / "manifest.json").find("\"run\""), std::string::npos);
}

// The manifest of an -o folder as `iwdsim size` reads it (io::read_manifest): a fifo in its place
// is refused unopened (it blocked the command until SIGKILL); a damaged one or one whose command
// is not text is refused as damaged.
TEST(Sizing, TheManifestOfTheOutputFolderIsReadAsInput) {
  const fs::path dir = test::scratch("sizing-manifest-as-input");
  const auto message_of = [](const fs::path& d) {
    try {
      campaign::check_sizing_dir(d);
    } catch (const io::InputError& e) {
      return e.diagnostics().to_string();
    }
    return std::string("accepted");
  };
  fs::create_directories(dir / "fifo");
  ASSERT_EQ(::mkfifo((dir / "fifo" / "manifest.json").c_str(), 0644), 0);
  EXPECT_NE(
      message_of(dir / "fifo").find("found a folder whose manifest.json is not a regular file"),
      std::string::npos)
      << message_of(dir / "fifo");
  test::write_text(dir / "number" / "manifest.json",
                   R"({"format": "iwdsim-result", "command": 1})");
  test::write_text(dir / "broken" / "manifest.json", R"({"command": "size")");
  for (const char* name : {"number", "broken"})
    EXPECT_NE(message_of(dir / name).find("found a folder whose manifest.json is damaged"),
              std::string::npos)
        << name << ": " << message_of(dir / name);
  test::write_text(dir / "size" / "manifest.json",
                   R"({"format": "iwdsim-result", "command": "size"})");
  EXPECT_EQ(message_of(dir / "size"), "accepted");
}

namespace {

struct BadPlan {
  const char* name;
  std::string text;
  std::string expected;  ///< after "error: PLAN:" — the line and the key
  std::string found;     ///< part of the message
};

}  // namespace

TEST(Sizing, MalformedPlansExitTwoWithTheirFileLineAndKey) {
  const std::string free_ok =
      "free:\n"                              // line 4
      "  - key: vehicle.cooling.flow_lpm\n"  // 5
      "    min: 10\n"                        // 6
      "    max: 30\n"                        // 7
      "    tolerance: 1\n";                  // 8
  const std::string target_ok =
      "targets:\n"                                                          // 9
      "  - { figure: max_motor_outlet_c, statistic: p95, at_most: 52 }\n";  // 10
  const std::vector<BadPlan> cases = {
      {"unknown-key",
       kRoutes +
           "free:\n  - key: vehicle.cooling.flo_lpm\n    min: 10\n    max: 30\n"
           "    tolerance: 1\n" +
           target_ok,
       "5: free[0].key:", "unknown key 'flo_lpm'"},
      {"min-not-below-max",
       kRoutes +
           "free:\n  - key: vehicle.cooling.flow_lpm\n    min: 30\n    max: 30\n"
           "    tolerance: 1\n" +
           target_ok,
       "7: free[0].max:", "not above min"},
      {"value-out-of-range",
       kRoutes +
           "free:\n  - key: vehicle.cooling.flow_lpm\n    min: -5\n    max: 30\n"
           "    tolerance: 1\n" +
           target_ok,
       "6: free[0].min:", "vehicle.cooling.flow_lpm=-5"},
      {"unknown-figure",
       kRoutes + free_ok +
           "targets:\n  - { figure: outlet, statistic: p95, "
           "at_most: 52 }\n",
       "10: targets[0].figure:", "'outlet'"},
      {"unknown-statistic",
       kRoutes + free_ok +
           "targets:\n  - { figure: max_motor_outlet_c, statistic: p99, at_most: 52 }\n",
       "10: targets[0].statistic:", "'p99'"},
      {"no-targets", kRoutes + free_ok, "1: targets:", "missing key"},
      {"empty-targets", kRoutes + free_ok + "targets: []\n", "9: targets:", "an empty list"},
      {"ci95-of-p95",
       kRoutes + free_ok +
           "targets:\n  - { figure: max_motor_outlet_c, statistic: p95, at_most: 52, bound: "
           "ci95 }\n",
       "10: targets[0].bound:", "'ci95' with statistic 'p95'"},
      {"three-free-variables",
       kRoutes + free_ok +
           "  - { key: vehicle.gear.ratio, values: [8, 10] }\n"  // 9
           "  - { key: vehicle.mass_kg, values: [20000] }\n" +   // 10
           target_ok,
       "10: free[2]:", "more than two"},
      {"unknown-plan-key", kRoutes + free_ok + target_ok + "grid: 3\n",
       "11: grid:", "unknown key 'grid'"},
      {"empty-key",
       kRoutes + "free:\n  - key: ''\n    min: 10\n    max: 30\n    tolerance: 1\n" + target_ok,
       "5: free[0].key:", "found '' (an empty key)"},
      {"key-every-job-sets",
       kRoutes + "free:\n  - key: output.rate_hz\n    min: 10\n    max: 30\n    tolerance: 1\n" +
           target_ok,
       "5: free[0].key:", "'output.rate_hz', which every job sets to 0"},
      {"swept-key-every-job-sets",
       kRoutes + free_ok + "  - { key: route.seed, values: [1, 2] }\n" + target_ok,
       "9: free[1].key:", "'route.seed', which every job sets to its seed of seeds:"},
      {"more-jobs-than-the-cap",
       "scenario: " + kScenario + "\nseeds: 1..10001\n" + free_ok + target_ok, "2: seeds:",
       "up to 1000100 jobs (1 case × 100 candidates × 1 road × 10001 seeds); allowed at most "
       "1000000 jobs"},
  };
  for (const BadPlan& b : cases) {
    const fs::path file = write_plan(std::string("bad-") + b.name, b.text);
    const fs::path out = file.parent_path() / "out";
    const test::CliResult r =
        test::iwdsim("size '" + file.string() + "' -o '" + out.string() + "'", file.parent_path());
    EXPECT_EQ(r.status, 2) << b.name << "\n" << r.err;
    const std::string line = "error: " + file.string() + ":" + b.expected;
    EXPECT_NE(r.err.find(line), std::string::npos) << b.name << ": no '" << line << "' in\n"
                                                   << r.err;
    EXPECT_NE(r.err.find(b.found), std::string::npos) << b.name << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << b.name << ": the folder was made";
    EXPECT_EQ(r.out, "") << b.name;
  }
}

// Fault injection (docs/interface.md "iwdsim size"): SIGTERM and SIGKILL at each named
// checkpoint of a sizing, a full disk, a read-only one, and damaged files of an earlier result.
// After each the earlier result is as it was, and a sizing run again gives the bytes of one
// that was never interrupted. A small plan: open loop on a constant road, 2 s per job, no
// handling map to measure.
namespace {

using test::Files;
using test::files_of;
using test::names_in;

/// The plan (and its scenario) in a fresh scratch folder; `tolerance` makes another plan.
fs::path fault_plan(const std::string& name, const std::string& tolerance = "0.05") {
  const fs::path d = test::scratch("sizing-fault-" + name);
  test::write_text(d / "s.yaml", "vehicle: " + std::string(IWDSIM_SOURCE_DIR) +
                                     "/vehicles/truck-4x4.yaml\n"
                                     "route: { constant: { length_m: 500 } }\n"
                                     "driver: { type: open_loop, h: [[0, 0], [0.5, 0.8]] }\n"
                                     "stop: { time_s: 2 }\n");
  for (const auto& [file, tol] :
       {std::pair<std::string, std::string>{"plan.yaml", tolerance}, {"other.yaml", "0.2"}})
    test::write_text(d / file,
                     "scenario: s.yaml\n"
                     "seeds: 1..2\n"
                     "free:\n"
                     "  - { key: motor_scale, min: 0.05, max: 1, tolerance: " +
                         tol +
                         " }\n"
                         "targets:\n"
                         "  - { figure: distance_m, statistic: mean, at_least: " +
                         std::to_string(kFaultDistanceM) + ", monotone: increasing }\n");
  return d;
}

std::string size_args(const fs::path& d, const fs::path& out, const char* plan = "plan.yaml") {
  return "size '" + (d / plan).string() + "' -o '" + out.string() + "' -j 1";
}

/// The files of the uninterrupted sizing of fault_plan()'s plan.yaml. Its folder is named
/// after the test that first asks, since ctest runs each test in its own process, in parallel.
const Files& reference() {
  static const Files ref = [] {
    const fs::path d = fault_plan(std::string("reference-") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto r = test::iwdsim(size_args(d, d / "out"), d);
    EXPECT_EQ(r.status, 0) << r.err;
    return files_of(d / "out");
  }();
  return ref;
}

/// A tmpfs of `size` mounted at `dir` for one test (root only), unmounted at its end.
struct Tmpfs {
  fs::path dir;
  bool mounted = false;
  Tmpfs(fs::path d, const std::string& options) : dir(std::move(d)) {
    fs::create_directories(dir);
    mounted = ::mount("iwdsim-test", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
  }
};

}  // namespace

TEST(SizingFaults, ReferenceSizingBisects) {
  const Files& ref = reference();
  ASSERT_EQ(ref.size(), 3u);
  const auto j = nlohmann::json::parse(ref.at("sizing.json"));
  EXPECT_TRUE(j["met"].get<bool>());
  std::size_t batches = 0;
  for (const auto& e : j["cases"][0]["evaluations"]) batches += e["stage"] == "bisection";
  EXPECT_GE(batches, 2u) << "the plan should reach several batches:\n" << ref.at("sizing.csv");
}

TEST(SizingFaults, SigtermAtEachCheckpointLeavesTheEarlierResultAndResumesToTheSameBytes) {
  for (const std::string point : {"batch", "between-files", "swap"}) {
    const fs::path d = fault_plan("term");
    const fs::path out = d / "results" / "out";
    ASSERT_EQ(test::iwdsim(size_args(d, out, "other.yaml"), d).status, 0);
    const Files before = files_of(out);
    const auto r = test::iwdsim(size_args(d, out), d,
                                "IWDSIM_TEST_SIGNAL_AT=" + point + " IWDSIM_TEST_SIGNAL=TERM" +
                                    (point == "batch" ? " IWDSIM_TEST_SIGNAL_COUNT=2" : ""));
    EXPECT_EQ(r.status, 143) << point << "\n" << r.err;
    EXPECT_NE(r.err.find("interrupted by SIGTERM"), std::string::npos) << point << r.err;
    EXPECT_TRUE(files_of(out) == before) << point;
    EXPECT_EQ(names_in(d / "results"), std::set<std::string>{"out"}) << point;
    const auto again = test::iwdsim(size_args(d, out), d);
    ASSERT_EQ(again.status, 0) << point << "\n" << again.err;
    EXPECT_TRUE(files_of(out) == reference()) << point;
  }
}

TEST(SizingFaults, SigkillAtEachCheckpointLeavesTheEarlierResultAndResumesToTheSameBytes) {
  for (const std::string point : {"batch", "between-files", "swap"}) {
    const fs::path d = fault_plan("kill");
    const fs::path out = d / "results" / "out";
    ASSERT_EQ(test::iwdsim(size_args(d, out, "other.yaml"), d).status, 0);
    const Files before = files_of(out);
    const fs::path fifo = d / "wait.fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const pid_t pid = test::spawn_iwdsim(
        size_args(d, out), d,
        "IWDSIM_TEST_WAIT_AT=" + point + " IWDSIM_TEST_WAIT_FIFO='" + fifo.string() + "'");
    const int fd = ::open(fifo.c_str(), O_WRONLY);  // returns once it waits at the point
    ASSERT_GE(fd, 0);
    ::kill(pid, SIGKILL);
    EXPECT_EQ(test::wait_iwdsim(pid), -1) << point;
    ::close(fd);
    EXPECT_TRUE(files_of(out) == before) << point;
    const auto again = test::iwdsim(size_args(d, out), d);
    ASSERT_EQ(again.status, 0) << point << "\n" << again.err;
    EXPECT_TRUE(files_of(out) == reference()) << point;
    // The killed sizing's temporary folder and lock are gone with the next one.
    EXPECT_EQ(names_in(d / "results"), std::set<std::string>{"out"}) << point;
  }
}

TEST(SizingFaults, FullDiskFailsWithoutDebrisAndTheEarlierResultStays) {
  const fs::path d = fault_plan("full");
  Tmpfs disk(d / "disk", "size=256k");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << strerror(errno);
  const fs::path out = disk.dir / "out";
  ASSERT_EQ(test::iwdsim(size_args(d, out, "other.yaml"), d).status, 0);
  const Files before = files_of(out);
  {
    // All but a few hundred bytes taken: sizing.json does not fit.
    struct statvfs st {};
    ASSERT_EQ(::statvfs(disk.dir.c_str(), &st), 0);
    const auto free_b = static_cast<std::size_t>(st.f_bavail) * st.f_frsize;
    ASSERT_GT(free_b, 4096u);
    test::write_text(disk.dir / "filler", std::string(free_b - 512, 'x'));
  }
  const auto r = test::iwdsim(size_args(d, out), d);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
  EXPECT_TRUE(files_of(out) == before);
  EXPECT_EQ(names_in(disk.dir), (std::set<std::string>{"filler", "out"}));
  fs::remove(disk.dir / "filler");
  const auto again = test::iwdsim(size_args(d, out), d);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(files_of(out) == reference());
}

TEST(SizingFaults, UnwritableFolderIsRefusedWithALocatedLineBeforeAnyJob) {
  const fs::path d = fault_plan("read-only");
  Tmpfs disk(d / "ro", "size=64k,mode=0755");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << strerror(errno);
  ASSERT_EQ(::mount("", disk.dir.c_str(), "", MS_REMOUNT | MS_RDONLY, nullptr), 0)
      << strerror(errno);
  const fs::path out = disk.dir / "out";
  const auto r = test::iwdsim(size_args(d, out), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: " + out.string() + ": found a path in '" + disk.dir.string() +
                       "', which this user cannot write"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("size  grid"), std::string::npos) << "a job ran:\n" << r.err;
}

TEST(SizingFaults, DamagedFilesOfAnEarlierResult) {
  const fs::path d = fault_plan("damaged");
  const fs::path out = d / "out";
  // A damaged sizing.json: the folder is the sizing's own, replaced whole.
  ASSERT_EQ(test::iwdsim(size_args(d, out, "other.yaml"), d).status, 0);
  {
    const std::string j = test::read_text(out / "sizing.json");
    test::write_text(out / "sizing.json", j.substr(0, j.size() / 2));
  }
  const auto r = test::iwdsim(size_args(d, out), d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(files_of(out) == reference());
  // A damaged manifest.json, or one that is not a regular file: the folder is not known to be
  // a sizing's; refused at once (no hang on a fifo), nothing changed.
  const std::string manifest = test::read_text(out / "manifest.json");
  for (const std::string damage : {"truncated", "no-command", "fifo", "folder"}) {
    fs::remove_all(out / "manifest.json");
    if (damage == "truncated") test::write_text(out / "manifest.json", manifest.substr(0, 40));
    if (damage == "no-command") test::write_text(out / "manifest.json", "{\"command\": 3}\n");
    if (damage == "fifo") {
      ASSERT_EQ(mkfifo((out / "manifest.json").c_str(), 0600), 0);
    }
    if (damage == "folder") fs::create_directory(out / "manifest.json");
    const Files before = damage == "fifo" || damage == "folder" ? Files{} : files_of(out);
    const auto bad = test::iwdsim(size_args(d, out), d);
    EXPECT_EQ(bad.status, 2) << damage << "\n" << bad.err;
    EXPECT_NE(bad.err.find("error: " + out.string() + ": found a folder whose manifest.json is"),
              std::string::npos)
        << damage << "\n"
        << bad.err;
    if (!before.empty()) {
      EXPECT_TRUE(files_of(out) == before) << damage;
    }
    EXPECT_EQ(test::read_text(out / "sizing.json"), reference().at("sizing.json")) << damage;
  }
}
