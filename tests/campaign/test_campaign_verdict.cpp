// The duty verdict in a campaign (docs/motors.md "The duty verdict", docs/campaigns.md §2 and
// §4): per job the verdict of its run in campaign.csv, per design point the share of routes on
// which each criterion meets in campaign.json and the report, all checked against the verdicts
// of the kept runs' own summary.json, counted here; a damaged verdict in a record is refused.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../cli/cli_fixture.hpp"
#include "campaign/job.hpp"
#include "io/diagnostics.hpp"
#include "io/json_file.hpp"

namespace iwdsim::campaign {
namespace {

namespace fs = std::filesystem;
using test::iwdsim;
using test::read_text;
using test::scratch;
using test::write_text;

/// campaign.csv as cells (no quoted fields in these plans).
std::vector<std::vector<std::string>> csv_cells(const fs::path& f) {
  std::vector<std::vector<std::string>> cells;
  std::istringstream lines(read_text(f));
  std::string line;
  while (std::getline(lines, line)) {
    cells.emplace_back();
    std::istringstream fields(line);
    std::string c;
    while (std::getline(fields, c, ',')) cells.back().push_back(c);
    if (!line.empty() && line.back() == ',') cells.back().emplace_back();
  }
  return cells;
}

/// The paper's motor as a datasheet (motors/paper-62kw.yaml) with an S1 curve of `s1_nm` N·m
/// at every speed, written into `d`; its path.
fs::path motor_with_s1(const fs::path& d, double s1_nm) {
  const fs::path src = fs::path(IWDSIM_SOURCE_DIR) / "motors";
  for (const char* f : {"paper-62kw-map.csv", "paper-62kw-copper.csv"})
    fs::copy_file(src / f, d / f, fs::copy_options::overwrite_existing);
  write_text(
      d / "motor.yaml",
      read_text(src / "paper-62kw.yaml") +
          fmt::format("continuous_torque:\n  speed_rpm: [0, 4000]\n  torque_nm: [{0}, {0}]\n",
                      s1_nm));
  return d / "motor.yaml";
}

/// Two gear ratios × two seeds on 200 m of the paper's soil road, the motor from `motor`.
std::string verdict_plan(const fs::path& motor) {
  return std::string("scenario: ") + IWDSIM_SOURCE_DIR +
         "/scenarios/paper-datasheet.yaml\n"
         "seeds: 1..2\n"
         "set: { stop.distance_m: 200, route.length_m: 200, vehicle.motor.datasheet: '" +
         motor.string() +
         "' }\n"
         "design:\n"
         "  grid:\n"
         "    vehicle.gear.ratio: [8, 12]\n";
}

// An S1 curve of 415 N·m lies between the whole-run RMS torques of the two seeds at gear ratio 8
// (about 428 and 403 N·m, 3 % either side): one route meets it and one fails, a share of 1/2.
constexpr double kS1Nm = 415.0;

TEST(CampaignVerdict, SharesPerDesignPointAreThoseOfTheKeptRunsVerdicts) {
  const fs::path d = scratch("campaign-verdict");
  write_text(d / "plan.yaml", verdict_plan(motor_with_s1(d, kS1Nm)));
  const auto r = iwdsim("campaign '" + (d / "plan.yaml").string() + "' -o '" +
                            (d / "out").string() + "' -j 2 --keep-runs",
                        d);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto cells = csv_cells(d / "out" / "campaign.csv");
  ASSERT_EQ(cells.size(), 5u);
  const auto cj = nlohmann::json::parse(read_text(d / "out" / "campaign.json"));
  ASSERT_TRUE(cj.contains("verdict_criteria"));
  const std::vector<std::string> criteria = cj["verdict_criteria"];
  auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < cells[0].size(); ++c)
      if (cells[0][c] == name) return c;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  // The verdict columns follow stop_reason, one per criterion in the order of the runs' verdict.
  const std::size_t stop = column("stop_reason");
  ASSERT_EQ(cells[0].size(), stop + 1 + criteria.size());
  std::map<std::string, std::vector<std::size_t>> judged, meeting;  // [criterion][point]
  bool mixed = false;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto sum = nlohmann::json::parse(
        read_text(d / "out" / "runs" / fmt::format("{:07d}", k) / "summary.json"));
    const auto& v = sum["verdict"];
    ASSERT_EQ(v["order"].get<std::vector<std::string>>(), criteria) << "job " << k;
    const auto& row = cells[k + 1];
    ASSERT_EQ(row.size(), cells[0].size()) << "job " << k;
    for (std::size_t c = 0; c < criteria.size(); ++c) {
      const auto& crit = v["criteria"][criteria[c]];
      EXPECT_EQ(cells[0][stop + 1 + c], "verdict_" + criteria[c]);
      const std::string want =
          !crit["judged"].get<bool>() ? "" : (crit["meets"].get<bool>() ? "1" : "0");
      EXPECT_EQ(row[stop + 1 + c], want) << "job " << k << " " << criteria[c];
      auto& j = judged[criteria[c]];
      auto& m = meeting[criteria[c]];
      j.resize(2);
      m.resize(2);
      if (crit["judged"].get<bool>()) {
        ++j[k / 2];
        if (crit["meets"].get<bool>()) ++m[k / 2];
      }
    }
  }
  for (std::size_t p = 0; p < 2; ++p) {
    const auto& pv = cj["design_points"][p]["verdict"];
    ASSERT_EQ(pv.size(), criteria.size());
    for (const auto& c : criteria) {
      const std::size_t n = judged[c][p], m = meeting[c][p];
      EXPECT_EQ(pv[c]["routes_judged"], n) << c << " at point " << p;
      EXPECT_EQ(pv[c]["routes_meeting"], m) << c << " at point " << p;
      if (n == 0) {
        EXPECT_TRUE(pv[c]["share"].is_null()) << c;
      } else {
        EXPECT_EQ(pv[c]["share"].get<double>(), static_cast<double>(m) / static_cast<double>(n));
      }
      if (m > 0 && m < n) mixed = true;
    }
  }
  // The S1 criterion is judged on every route, and holds on some and not on others.
  ASSERT_TRUE(judged.count("s1_rms"));
  EXPECT_EQ(judged["s1_rms"][0] + judged["s1_rms"][1], 4u);
  EXPECT_TRUE(mixed) << "no design point with a share between 0 and 1: choose kS1Nm again";
  // Without the winding model the winding criterion is not judged: an empty share.
  ASSERT_TRUE(judged.count("winding_temperature"));
  EXPECT_TRUE(cj["design_points"][0]["verdict"]["winding_temperature"]["share"].is_null());
  // The report's table of shares.
  const std::string html = read_text(d / "out" / "report.html");
  EXPECT_NE(html.find("id=\"table-points-verdict\""), std::string::npos);
  EXPECT_NE(html.find(fmt::format("{} / {}", meeting["s1_rms"][0], judged["s1_rms"][0])),
            std::string::npos);
}

TEST(CampaignVerdict, AMotorWithoutRatingsHasNoVerdictColumnsKeysOrTable) {
  const fs::path d = scratch("campaign-no-verdict");
  write_text(d / "plan.yaml", std::string("scenario: ") + IWDSIM_SOURCE_DIR +
                                  "/scenarios/paper-8x8-soil.yaml\nseeds: 1\n"
                                  "set: { stop.distance_m: 50, route.length_m: 50 }\n");
  const auto r = iwdsim(
      "campaign '" + (d / "plan.yaml").string() + "' -o '" + (d / "out").string() + "' -j 1", d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(d / "out" / "campaign.csv").find("verdict"), std::string::npos);
  EXPECT_EQ(read_text(d / "out" / "campaign.json").find("verdict"), std::string::npos);
  EXPECT_EQ(read_text(d / "out" / "rows" / "0000000.json").find("verdict"), std::string::npos);
  EXPECT_EQ(read_text(d / "out" / "report.html").find("table-points-verdict"), std::string::npos);
}

/// A job record with `verdict` as its verdict member.
std::string record_with(const std::string& verdict) {
  JobResult r;
  r.figures.assign(figure_defs().size(), 1.0);
  r.stop_reason = "distance";
  r.histogram.speed_bins = 1;
  r.histogram.torque_bins = 1;
  r.histogram.seconds = {1.0};
  nlohmann::json j = to_record(r);
  j["verdict"] = nlohmann::json::parse(verdict);
  return j.dump(1);
}

std::string refusal(const std::string& text) {
  const io::JsonSource src{"out/rows/0000000.json", "a job record written by iwdsim campaign",
                           "remove it to run the job again"};
  try {
    (void)from_record(io::parse_json_text(text, src).root());
  } catch (const io::InputError& e) {
    return e.diagnostics().to_string();
  }
  return "accepted";
}

TEST(CampaignVerdict, ARecordsVerdictReadsBackAndADamagedOneIsRefusedNamingFileAndKey) {
  const std::string good = record_with(
      R"([{"criterion": "peak_torque", "meets": 1}, {"criterion": "s1_rms", "meets": 0},
          {"criterion": "winding_temperature", "meets": null}])");
  ASSERT_EQ(refusal(good), "accepted");
  const io::JsonSource src{"r.json", "a record", ""};
  const JobResult back = from_record(io::parse_json_text(good, src).root());
  const std::vector<std::pair<std::string, int>> want = {
      {"peak_torque", kMeets}, {"s1_rms", kFails}, {"winding_temperature", kNotJudged}};
  EXPECT_EQ(back.verdict, want);
  EXPECT_EQ(to_record(back)["verdict"], nlohmann::json::parse(good)["verdict"]);
  // fuzz/fuzz_record.cpp's invariant: a record written back reads back as written.
  const nlohmann::json written = to_record(back);
  EXPECT_EQ(to_record(from_record(io::parse_json_text(written.dump(), src).root())), written);
  for (const auto& [verdict, key] : std::vector<std::pair<std::string, std::string>>{
           {R"([{"criterion": "peak_torque", "meets": 2}])", "verdict[0].meets"},
           {R"([{"criterion": "peak_torque", "meets": true}])", "verdict[0].meets"},
           {R"([{"criterion": "peak_torque"}])", "verdict[0]"},
           {R"([{"criterion": "a.b", "meets": 1}])", "verdict[0].criterion"},
           {R"([{"criterion": "x", "meets": 1}, {"criterion": "x", "meets": 0}])",
            "verdict[1].criterion"},
           {R"([])", "verdict"},
           {R"({"peak_torque": 1})", "verdict"}}) {
    const std::string e = refusal(record_with(verdict));
    EXPECT_NE(e.find("out/rows/0000000.json"), std::string::npos) << verdict << ": " << e;
    EXPECT_NE(e.find(key), std::string::npos) << verdict << ": " << e;
  }
}

}  // namespace
}  // namespace iwdsim::campaign
