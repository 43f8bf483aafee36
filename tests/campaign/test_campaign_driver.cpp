// A campaign whose jobs a caller's driver drives (campaign::CampaignOptions::make_driver, what the
// Python module's iwdsim.campaign(driver=…) gives; docs/campaigns.md §3, docs/python.md): every
// frame of every job is the driver's, the records, the state and campaign.json name it, any
// schedule gives the same bytes, and a folder resumes only with the driver it was started with.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::campaign {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::scratch;
using test::write_text;

/// Frames driven by every ConstantDriver of the test process.
std::atomic<long> g_frames{0};

/// A fixed motor command, no steering, no brake; counts its frames.
class ConstantDriver final : public core::Driver {
 public:
  core::DriverInput command(const core::Observation&) override {
    ++g_frames;
    return {0.3, 0.0, 0.0};
  }
  std::string describe() const override { return "test constant 0.3"; }
  std::unique_ptr<core::Driver> clone() const override {
    return std::make_unique<ConstantDriver>(*this);
  }
};

/// Three jobs (three seeds) of 100 m on the paper's soil road.
Plan plan_in(const fs::path& d) {
  write_text(d / "plan.yaml", std::string("scenario: ") + IWDSIM_SOURCE_DIR +
                                  "/scenarios/paper-8x8-soil.yaml\n"
                                  "seeds: 1..3\n"
                                  "set: { stop.distance_m: 100 }\n");
  return load_plan(d / "plan.yaml");
}

CampaignOptions driven(int threads) {
  CampaignOptions opt;
  opt.threads = threads;
  opt.make_driver = [](const sim::Scenario&, const core::VehicleModel&,
                       const std::shared_ptr<const core::Route>&) {
    return std::make_unique<ConstantDriver>();
  };
  opt.driver = "test constant";
  return opt;
}

/// The text of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string refusal(F f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CampaignDriver, DrivesEveryFrameOfEveryJobAndIsRecorded) {
  const fs::path d = scratch("campaign-driver");
  const Plan plan = plan_in(d);
  g_frames = 0;
  run_campaign(plan, d / "one", driven(1));
  const long frames = g_frames.exchange(0);
  run_campaign(plan, d / "two", driven(2));
  EXPECT_EQ(g_frames.load(), frames);
  for (const char* f : {"campaign.csv", "campaign.json"})
    EXPECT_EQ(read_text(d / "one" / f), read_text(d / "two" / f)) << f;
  // Every frame of each job's duration was the driver's: frames = duration_s / frame_s (0.01 s).
  std::istringstream csv(read_text(d / "one" / "campaign.csv"));
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.rfind("job,point,road,seed,distance_m,duration_s,", 0), 0u) << line;
  double seconds = 0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::istringstream in(line);
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    seconds += std::stod(cells[5]);
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(frames, std::lround(seconds / 0.01));
  const auto cj = nlohmann::json::parse(read_text(d / "one" / "campaign.json"));
  EXPECT_EQ(cj["driver"], "test constant");
  const auto state = nlohmann::json::parse(read_text(d / "one" / "campaign-state.json"));
  EXPECT_EQ(state["driver"], "test constant");
  for (const char* rec : {"0000000.json", "0000001.json", "0000002.json"}) {
    const auto r = nlohmann::json::parse(read_text(d / "one" / "rows" / rec));
    EXPECT_EQ(r["driver"], "test constant 0.3") << rec;  // the driver's own describe()
  }
  // The scenario's driver writes none of these keys.
  run_campaign(plan, d / "own", CampaignOptions{});
  EXPECT_FALSE(nlohmann::json::parse(read_text(d / "own" / "campaign.json")).contains("driver"));
  EXPECT_FALSE(
      nlohmann::json::parse(read_text(d / "own" / "campaign-state.json")).contains("driver"));
  EXPECT_FALSE(
      nlohmann::json::parse(read_text(d / "own" / "rows" / "0000000.json")).contains("driver"));
  EXPECT_NE(read_text(d / "own" / "campaign.csv"), read_text(d / "one" / "campaign.csv"));
}

TEST(CampaignDriver, FolderResumesOnlyWithItsDriver) {
  const fs::path d = scratch("campaign-driver-resume");
  const Plan plan = plan_in(d);
  run_campaign(plan, d / "c", driven(2));
  const std::string state = read_text(d / "c" / "campaign-state.json");
  std::string why = refusal([&] { run_campaign(plan, d / "c", CampaignOptions{}); });
  EXPECT_NE(why.find("a campaign started with the driver 'test constant' (this run: the "
                     "scenario's driver)"),
            std::string::npos)
      << why;
  CampaignOptions other = driven(1);
  other.driver = "test other";
  why = refusal([&] { run_campaign(plan, d / "c", other); });
  EXPECT_NE(why.find("(this run: the driver 'test other')"), std::string::npos) << why;
  EXPECT_EQ(read_text(d / "c" / "campaign-state.json"), state);
  EXPECT_EQ(refusal([&] { run_campaign(plan, d / "c", driven(1)); }), "");
  // A folder of the scenario's driver takes no caller's driver.
  run_campaign(plan, d / "own", CampaignOptions{});
  why = refusal([&] { run_campaign(plan, d / "own", driven(1)); });
  EXPECT_NE(why.find("the scenario's driver (this run: the driver 'test constant')"),
            std::string::npos)
      << why;
}

TEST(CampaignDriver, FactoryAndDescriptionGoTogether) {
  const fs::path d = scratch("campaign-driver-options");
  const Plan plan = plan_in(d);
  CampaignOptions opt = driven(1);
  opt.driver.clear();
  EXPECT_THROW(run_campaign(plan, d / "a", opt), std::invalid_argument);
  CampaignOptions named;
  named.driver = "test constant";
  EXPECT_THROW(run_campaign(plan, d / "b", named), std::invalid_argument);
  EXPECT_FALSE(fs::exists(d / "a"));
  EXPECT_FALSE(fs::exists(d / "b"));
}

TEST(CampaignDriver, DamagedDriverKeysAreRefused) {
  const std::string head =
      R"({"format": "iwdsim-campaign-state", "format_version": 1, "plan": "/p.yaml",
          "plan_hash": "h", "build_id": "b", "jobs": 3, "shard": null, )";
  EXPECT_EQ(state_from_text(head + R"("driver": "python Cruise"})", "s.json").driver,
            "python Cruise");
  for (const char* bad : {R"("driver": ""})", R"("driver": 3})"}) {
    const std::string why = refusal([&] { state_from_text(head + bad, "s.json"); });
    EXPECT_NE(why.find("driver"), std::string::npos) << bad << ": " << why;
  }
}

}  // namespace
}  // namespace iwdsim::campaign
