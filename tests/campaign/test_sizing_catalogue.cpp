// Catalogue sizing (docs/sizing.md "Catalogue sizing"): the lightest shipped motor datasheet that
// meets a target, checked against every candidate run apart through `iwdsim run`; a catalogue
// that none meets; a gear ratio swept with it; interruption; and a campaign design over
// datasheets, its paths relative to the plan. Short routes (200 m of the paper's soil road, 2
// seeds) keep it fast.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "campaign/campaign.hpp"
#include "campaign/job.hpp"
#include "campaign/plan.hpp"
#include "campaign/sizing.hpp"
#include "io/batch.hpp"
#include "io/diagnostics.hpp"
#include "io/motor_file.hpp"
#include "io/scenario.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = IWDSIM_SOURCE_DIR;
/// The shipped motors that give a mass, in the plan's order (not the order of their masses).
const std::vector<std::string> kMotors = {"uqm-powerphase-100.yaml", "honda-pm49.yaml",
                                          "westinghouse-ac75.yaml"};
const std::vector<std::uint64_t> kSeeds = {1, 2};
constexpr const char* kStop = "stop.distance_m: 200, route.length_m: 200";

/// A scratch folder holding a copy of the shipped motors in motors/, which its plans name
/// relative to themselves.
fs::path folder_with_motors(const std::string& name) {
  const fs::path d = test::scratch("sizing-catalogue-" + name);
  fs::copy(kSource / "motors", d / "motors",
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return d;
}

/// `iwdsim size` of d/plan -o d/out (the command runs in the source folder).
std::string size_args(const fs::path& d, const char* plan, const char* out, int jobs = 1) {
  return fmt::format("size '{}' -o '{}' -j {}", (d / plan).string(), (d / out).string(), jobs);
}

std::string catalogue_list() {
  std::string s;
  for (const auto& m : kMotors) s += (s.empty() ? "" : ", ") + ("motors/" + m);
  return "[" + s + "]";
}

/// A catalogue plan over kMotors: the mean average speed at least `limit` km/h.
std::string catalogue_plan(double limit, const std::string& more_free = "") {
  return fmt::format(
      "scenario: {}/scenarios/paper-datasheet.yaml\n"
      "seeds: 1..2\n"
      "set: {{ {} }}\n"
      "free:\n"
      "  - key: vehicle.motor.datasheet\n"
      "    catalogue: {}\n"
      "    order: mass\n"
      "{}"
      "targets:\n"
      "  - {{ figure: average_speed_kmh, statistic: mean, at_least: {} }}\n",
      kSource.string(), kStop, catalogue_list(), more_free, limit);
}

/// Every motor of kMotors run apart, through the path of `iwdsim run` (io::load_scenario with
/// the datasheet's absolute path as --set gives it, io::run_batch) on each seed: the average
/// speed of its summary.json [km/h], and the mean over the seeds. None of the sizing or campaign
/// code; the handling maps are shared with the sizings below (one per vehicle, measured once).
class CatalogueAgainstRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // A folder of this process's own: ctest runs the suite's tests as processes side by side.
    const fs::path d = test::scratch(fmt::format("sizing-catalogue-runs-{}", ::getpid()));
    for (const auto& m : kMotors) {
      io::Diagnostics diag;
      const io::MotorDatasheet ds = io::read_motor_datasheet(kSource / "motors" / m, diag);
      ASSERT_TRUE(diag.empty()) << diag.to_string();
      mass_[m] = ds.mass_kg;
      double sum = 0;
      for (std::uint64_t seed : kSeeds) {
        const io::Scenario sc =
            io::load_scenario(kSource / "scenarios" / "paper-datasheet.yaml",
                              {{"vehicle.motor.datasheet", (kSource / "motors" / m).string()},
                               {"stop.distance_m", "200"},
                               {"route.length_m", "200"},
                               {"output.rate_hz", "0"}},
                              seed);
        io::BatchOptions opt;
        opt.handling_maps = &maps();
        const io::BatchResult r = io::run_batch(sc, d / fmt::format("{}-{}", m, seed), opt);
        const double v = r.summary["average_speed_kmh"].get<double>();
        speed_[m].push_back(v);
        sum += v;
      }
      mean_[m] = sum / static_cast<double>(kSeeds.size());
      std::printf("%-26s %6.1f kg: average speed %.6f, %.6f km/h, mean %.6f km/h\n", m.c_str(),
                  mass_[m], speed_[m][0], speed_[m][1], mean_[m]);
    }
  }
  /// kMotors by mass (the lightest first).
  static std::vector<std::string> by_mass() {
    std::vector<std::string> v = kMotors;
    std::stable_sort(v.begin(), v.end(), [](const std::string& a, const std::string& b) {
      return mass_[a] < mass_[b];
    });
    return v;
  }
  /// A limit between the mean speeds of the lightest motor and the fastest: the lightest fails
  /// it, some other meets it.
  static double limit() {
    const auto order = by_mass();
    double fastest = 0;
    for (const auto& m : kMotors) fastest = std::max(fastest, mean_[m]);
    return (mean_[order.front()] + fastest) / 2;
  }
  static sim::HandlingMaps& maps() {
    static sim::HandlingMaps m;
    return m;
  }
  static std::map<std::string, double> mass_, mean_;
  static std::map<std::string, std::vector<double>> speed_;
};

std::map<std::string, double> CatalogueAgainstRuns::mass_, CatalogueAgainstRuns::mean_;
std::map<std::string, std::vector<double>> CatalogueAgainstRuns::speed_;

}  // namespace

TEST_F(CatalogueAgainstRuns, PicksTheFirstDatasheetInMassOrderThatMeetsTheTarget) {
  const auto order = by_mass();
  const double lim = limit();
  ASSERT_LT(mean_[order.front()], lim) << "the lightest meets the limit: nothing to search";
  // The answer by inspection: the first in mass order whose mean meets the limit.
  std::size_t expected = 0;
  while (expected < order.size() && !(mean_[order[expected]] >= lim)) ++expected;
  ASSERT_LT(expected, order.size());

  const fs::path d = folder_with_motors("first-feasible");
  test::write_text(d / "plan.yaml", catalogue_plan(lim));
  const campaign::SizingPlan plan = campaign::load_sizing_plan(d / "plan.yaml");
  ASSERT_TRUE(plan.minimised.is_catalogue());
  ASSERT_EQ(plan.minimised.catalogue.size(), kMotors.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(plan.minimised.catalogue[k].path, "motors/" + order[k]) << k;
    EXPECT_EQ(plan.minimised.catalogue[k].mass_kg, mass_[order[k]]) << k;
  }
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps());
  ASSERT_EQ(s.cases.size(), 1u);
  const campaign::SizingCase& c = s.cases[0];
  ASSERT_TRUE(c.met);
  EXPECT_EQ(c.answer, static_cast<double>(expected));
  EXPECT_EQ(plan.minimised.catalogue[static_cast<std::size_t>(c.answer)].path,
            "motors/" + order[expected]);
  // Evaluated in order, each once, up to the answer and no further; the figures those of the
  // runs apart (common random numbers: the same routes, bit-reproducible jobs).
  ASSERT_EQ(c.evaluations.size(), expected + 1);
  for (std::size_t k = 0; k < c.evaluations.size(); ++k) {
    const campaign::Evaluation& e = c.evaluations[k];
    EXPECT_EQ(e.x, static_cast<double>(k));
    EXPECT_EQ(e.stage, "catalogue");
    EXPECT_EQ(e.all_met, k == expected) << order[k];
    const double residual = e.values[0] - mean_[order[k]];
    std::printf("%s: sizing %.12f km/h, run apart %.12f km/h, residual %.3g\n", order[k].c_str(),
                e.values[0], mean_[order[k]], residual);
    EXPECT_NEAR(e.values[0], mean_[order[k]], 1e-9 * mean_[order[k]]);
  }
  ASSERT_TRUE(c.below.has_value());
  EXPECT_EQ(*c.below, static_cast<double>(expected - 1));
  EXPECT_EQ(c.binding, std::vector<std::size_t>{0});
  EXPECT_TRUE(c.warnings.empty()) << c.warnings.front();

  // The files name the chosen datasheet with its mass and rated power, and list every candidate.
  const nlohmann::json j = nlohmann::json::parse(campaign::sizing_json(plan, s));
  EXPECT_EQ(j["chosen"]["path"], "motors/" + order[expected]);
  EXPECT_EQ(j["chosen"]["mass_kg"].get<double>(), mass_[order[expected]]);
  EXPECT_GT(j["chosen"]["rated_power_kw"].get<double>(), 0.0);
  EXPECT_TRUE(j["chosen"]["swept_value"].is_null());
  EXPECT_EQ(j["cases"][0]["answer"], "motors/" + order[expected]);
  ASSERT_EQ(j["cases"][0]["evaluations"].size(), expected + 1);
  EXPECT_EQ(j["cases"][0]["evaluations"][0]["datasheet"], "motors/" + order[0]);
  const std::string csv = campaign::sizing_csv(plan, s);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "evaluation,stage,vehicle.motor.datasheet,mass_kg,rated_power_kw,jobs,failed_jobs,"
            "target1_average_speed_kmh_mean,target1_met,met");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), expected + 2);
}

TEST_F(CatalogueAgainstRuns, NoDatasheetMeetsTheTargetIsMetFalseWithEveryOneTried) {
  // Above the fastest mean: every datasheet is run, none is chosen. (The command's exit status 0
  // and stdout of such a sizing: SizingCatalogue.SigtermAfterABatch… below.)
  const auto order = by_mass();
  double fastest = 0;
  for (const auto& m : kMotors) fastest = std::max(fastest, mean_[m]);
  const fs::path d = folder_with_motors("none");
  test::write_text(d / "plan.yaml", catalogue_plan(fastest + 1));
  const campaign::SizingPlan plan = campaign::load_sizing_plan(d / "plan.yaml");
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps());
  EXPECT_FALSE(s.met);
  const std::string summary = campaign::sizing_summary(plan, s);
  EXPECT_NE(summary.find("none: no vehicle.motor.datasheet of the catalogue meets every target "
                         "(met: false)"),
            std::string::npos)
      << summary;
  const nlohmann::json j = nlohmann::json::parse(campaign::sizing_json(plan, s));
  EXPECT_FALSE(j["met"].get<bool>());
  EXPECT_TRUE(j["chosen"].is_null());
  const auto& c = j["cases"][0];
  EXPECT_TRUE(c["answer"].is_null());
  EXPECT_TRUE(c["below"].is_null());
  ASSERT_EQ(c["evaluations"].size(), kMotors.size());  // every datasheet tried
  std::string best;
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(c["evaluations"][k]["datasheet"], "motors/" + order[k]);
    EXPECT_FALSE(c["evaluations"][k]["met"].get<bool>());
    if (mean_[order[k]] == fastest) best = "motors/" + order[k];
  }
  EXPECT_FALSE(c["targets_best"][0]["met_somewhere"].get<bool>());
  EXPECT_EQ(c["targets_best"][0]["at"], best);
  EXPECT_EQ(c["targets_best"][0]["best"].get<double>(), fastest);
}

TEST_F(CatalogueAgainstRuns, SweptGearRatioChoosesTheLightestDatasheetOverTheRatios) {
  // At each ratio the first datasheet in mass order that meets the target; the chosen one the
  // earliest of those in mass order, the first ratio of equal ones.
  const fs::path d = folder_with_motors("swept");
  test::write_text(d / "plan.yaml",
                   catalogue_plan(limit(), "  - { key: vehicle.gear.ratio, values: [10, 16] }\n"));
  const campaign::SizingPlan plan = campaign::load_sizing_plan(d / "plan.yaml");
  const campaign::Sizing s = campaign::run_sizing(plan, 2, maps());
  ASSERT_EQ(s.cases.size(), 2u);
  std::optional<std::size_t> chosen;
  for (std::size_t i = 0; i < 2; ++i) {
    const campaign::SizingCase& c = s.cases[i];
    for (std::size_t k = 0; k < c.evaluations.size(); ++k) {
      EXPECT_EQ(c.evaluations[k].all_met, c.met && k + 1 == c.evaluations.size());
      std::printf("ratio %s: %s mean %.6f km/h\n", c.swept_value->c_str(),
                  plan.minimised.catalogue[k].path.c_str(), c.evaluations[k].values[0]);
    }
    if (c.met && (!chosen || c.answer < s.cases[*chosen].answer)) chosen = i;
  }
  ASSERT_TRUE(chosen.has_value());
  EXPECT_EQ(s.smallest, chosen);
  // Ratio 10 is the vehicle's own (vehicles/paper-8x8-datasheet.yaml): the figures of the runs
  // apart, and the answer of the plan without the sweep.
  const auto order = by_mass();
  for (const campaign::Evaluation& e : s.cases[0].evaluations)
    EXPECT_NEAR(e.values[0], mean_[order[static_cast<std::size_t>(e.x)]],
                1e-9 * mean_[order[static_cast<std::size_t>(e.x)]]);
  std::size_t expected = 0;
  while (expected < order.size() && !(mean_[order[expected]] >= limit())) ++expected;
  ASSERT_TRUE(s.cases[0].met);
  EXPECT_EQ(s.cases[0].answer, static_cast<double>(expected));
  const nlohmann::json j = nlohmann::json::parse(campaign::sizing_json(plan, s));
  EXPECT_EQ(j["chosen"]["swept_key"], "vehicle.gear.ratio");
  EXPECT_EQ(j["chosen"]["swept_value"], *s.cases[*chosen].swept_value);
  EXPECT_EQ(j["chosen"]["path"],
            plan.minimised.catalogue[static_cast<std::size_t>(s.cases[*chosen].answer)].path);
}

TEST_F(CatalogueAgainstRuns, CampaignDesignOverDatasheetsResolvesThePathsAgainstThePlan) {
  // A campaign design over the datasheets, named relative to the plan's folder (not to the
  // vehicle file, as --set names them): each job's figures are those of the run apart.
  const fs::path d = folder_with_motors("campaign");
  std::string values;
  for (const auto& m : kMotors) values += (values.empty() ? "" : ", ") + ("motors/" + m);
  test::write_text(d / "plan.yaml", fmt::format("scenario: {}/scenarios/paper-datasheet.yaml\n"
                                                "seeds: 1..2\n"
                                                "set: {{ {} }}\n"
                                                "design:\n"
                                                "  grid:\n"
                                                "    vehicle.motor.datasheet: [{}]\n",
                                                kSource.string(), kStop, values));
  const campaign::Plan plan = campaign::load_plan(d / "plan.yaml");
  ASSERT_EQ(plan.points.size(), kMotors.size());
  EXPECT_EQ(plan.handling_maps, kMotors.size());  // one vehicle per datasheet
  std::vector<std::size_t> jobs(plan.jobs());
  std::iota(jobs.begin(), jobs.end(), std::size_t{0});
  const auto results = campaign::run_jobs(plan, jobs, 2, maps());
  std::size_t col = 0;
  while (std::string(campaign::figure_defs()[col].column) != "average_speed_kmh") ++col;
  for (std::size_t p = 0; p < kMotors.size(); ++p) {
    EXPECT_EQ(plan.points[p].values.at(0).second, "motors/" + kMotors[p]);  // the label as written
    for (std::size_t s = 0; s < kSeeds.size(); ++s)
      EXPECT_NEAR(results[p * kSeeds.size() + s].figures[col], speed_[kMotors[p]][s],
                  1e-9 * speed_[kMotors[p]][s])
          << kMotors[p] << " seed " << kSeeds[s];
  }
}

// Interruption of a catalogue sizing (docs/interface.md "The contract of `iwdsim size`"): SIGTERM
// after its second batch (datasheet) leaves the earlier result, and a sizing run again gives the
// bytes of one never interrupted. Open loop on a constant road, 2 s per job, no handling map.
TEST(SizingCatalogue, SigtermAfterABatchLeavesTheEarlierResultAndRunsAgainToTheSameBytes) {
  const fs::path d = folder_with_motors("term");
  test::write_text(d / "s.yaml", "vehicle: " + (kSource / "tests/cli/bad_input/files").string() +
                                     "/truck-datasheet.yaml\n"
                                     "route: { constant: { length_m: 500 } }\n"
                                     "driver: { type: open_loop, h: [[0, 0], [0.5, 0.8]] }\n"
                                     "stop: { time_s: 2 }\n");
  for (const auto& [file, limit] :
       {std::pair<std::string, std::string>{"plan.yaml", "1000"}, {"other.yaml", "0"}})
    test::write_text(d / file,
                     "scenario: s.yaml\n"
                     "seeds: 1..2\n"
                     "free:\n"
                     "  - { key: vehicle.motor.datasheet, catalogue: " +
                         catalogue_list() +
                         " }\n"
                         "targets:\n"
                         "  - { figure: distance_m, statistic: mean, at_least: " +
                         limit + " }\n");
  const auto ref = test::iwdsim(size_args(d, "plan.yaml", "ref"), d);
  ASSERT_EQ(ref.status, 0) << ref.err;
  // No datasheet drives 1000 m in 2 s: met nowhere, exit status 0, said on stdout.
  EXPECT_NE(ref.out.find("answer         none: no vehicle.motor.datasheet of the catalogue meets "
                         "every target (met: false)"),
            std::string::npos)
      << ref.out;
  EXPECT_NE(ref.out.find("met            false: no datasheet of the catalogue meets every target"),
            std::string::npos)
      << ref.out;
  const test::Files reference = test::files_of(d / "ref");
  const auto rj = nlohmann::json::parse(reference.at("sizing.json"));
  ASSERT_EQ(rj["cases"][0]["evaluations"].size(), kMotors.size());  // met nowhere: 3 batches
  ASSERT_EQ(test::iwdsim(size_args(d, "other.yaml", "out"), d).status, 0);
  const test::Files before = test::files_of(d / "out");
  const auto r = test::iwdsim(
      size_args(d, "plan.yaml", "out"), d,
      "IWDSIM_TEST_SIGNAL_AT=batch IWDSIM_TEST_SIGNAL=TERM IWDSIM_TEST_SIGNAL_COUNT=2");
  EXPECT_EQ(r.status, 143) << r.err;
  EXPECT_TRUE(test::files_of(d / "out") == before);
  const auto again = test::iwdsim(size_args(d, "plan.yaml", "out", 2), d);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_TRUE(test::files_of(d / "out") == reference);
}

// Plans the catalogue refuses at their line, with exit status 2 and no folder made.
TEST(SizingCatalogue, MalformedCataloguePlansExitTwoAtTheirLine) {
  const fs::path d = folder_with_motors("bad");
  const std::string head = "scenario: " + kSource.string() +
                           "/scenarios/paper-datasheet.yaml\n"
                           "seeds: 1..2\n"
                           "free:\n";  // lines 1-3
  const std::string target = "targets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"  - { key: vehicle.motor.datasheet, catalogue: [motors/honda-pm49.yaml, motors/none.yaml] "
       "}\n",
       "4: free[0].catalogue[1]:", "'motors/none.yaml' (no such file"},
      {"  - { key: vehicle.motor.datasheet, catalogue: [] }\n",
       "4: free[0].catalogue:", "found an empty list"},
      {"  - { key: vehicle.motor.datasheet, catalogue: [motors/honda-pm49.yaml], order: price }\n",
       "4: free[0].order:", "'price'"},
      {"  - { key: vehicle.gear.ratio, catalogue: [motors/honda-pm49.yaml] }\n",
       "4: free[0].catalogue:", "a catalogue on key 'vehicle.gear.ratio'"},
      {"  - { key: vehicle.motor.datasheet, catalogue: [motors/honda-pm49.yaml] }\n"
       "  - { key: motor_scale, values: [1, 2] }\n",
       "5: free[1].key:", "'motor_scale' beside a catalogue"},
      {"  - { key: vehicle.motor.datasheet, catalogue: [motors/paper-62kw.yaml] }\n",
       "4: free[0].catalogue[0]:", "the datasheet gives no mass_kg"},
      {"  - { key: vehicle.motor.datasheet, catalogue: [motors/honda-pm49.yaml, "
       "motors/../motors/honda-pm49.yaml] }\n",
       "4: free[0].catalogue[1]:", "a datasheet named a second time"},
      {"  - { key: vehicle.motor.datasheet, min: 1, max: 2, tolerance: 0.1 }\n",
       "4: free[0].key:", "'vehicle.motor.datasheet' without catalogue"},
  };
  for (const auto& [free, where, found] : cases) {
    test::write_text(d / "plan.yaml", head + free + target);
    const auto r = test::iwdsim(size_args(d, "plan.yaml", "out"), d);
    EXPECT_EQ(r.status, 2) << free << r.err;
    EXPECT_NE(r.err.find("error: " + (d / "plan.yaml").string() + ":" + where), std::string::npos)
        << free << r.err;
    EXPECT_NE(r.err.find(found), std::string::npos) << free << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << free;
  }
  // A base vehicle whose motor is given by its parameters: no datasheet can replace them.
  test::write_text(
      d / "plan.yaml",
      "scenario: " + kSource.string() +
          "/scenarios/paper-8x8-soil.yaml\nseeds: 1..2\nfree:\n"
          "  - { key: vehicle.motor.datasheet, catalogue: [motors/honda-pm49.yaml] }\n" +
          target);
  const auto r = test::iwdsim(size_args(d, "plan.yaml", "out"), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("error: " + (d / "plan.yaml").string() +
                       ":4: free[0].key: found a catalogue of datasheets for a "
                       "base vehicle whose motor is given by its parameters"),
            std::string::npos)
      << r.err;
}
