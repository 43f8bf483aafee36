// Tests of the campaign report (docs/report.md, "The campaign report"): built from a real small
// campaign, every section there, the charts' data the campaign's own, offline, deterministic, and
// a broken campaign.json told as bad input. The browser test is in
// test_campaign_report_browser.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/diagnostics.hpp"
#include "report/campaign_report.hpp"
#include "report_fixture.hpp"

namespace fs = std::filesystem;
using iwdsim::testing::slurp;
using iwdsim::testing::small_campaign_dir;
using nlohmann::json;

namespace {

/// The JSON block the charts are drawn from.
json report_data(const std::string& html) {
  const std::string tag = "id=\"iwdsim-data\">";
  const auto a = html.find(tag);
  if (a == std::string::npos) return json();
  const auto b = html.find("</script>", a);
  return json::parse(html.substr(a + tag.size(), b - a - tag.size()));
}

std::vector<json> charts_of(const json& data, const std::string& kind) {
  std::vector<json> out;
  for (const auto& c : data["charts"])
    if (c["kind"] == kind) out.push_back(c);
  return out;
}

/// campaign.csv's cells, by row, split at commas (the small campaign has no quoted field).
std::vector<std::vector<std::string>> csv_cells(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(file));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> r;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) r.push_back(cell);
    if (!line.empty() && line.back() == ',') r.push_back("");
    rows.push_back(r);
  }
  return rows;
}

/// A folder with the small campaign's campaign.csv and `campaign_json` as its campaign.json.
fs::path broken_copy(const std::string& name, const std::string* campaign_json) {
  const fs::path dir = iwdsim::testing::report_out_root() / "campaign-broken" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(small_campaign_dir() / "campaign.csv", dir / "campaign.csv");
  if (campaign_json) std::ofstream(dir / "campaign.json") << *campaign_json;
  return dir;
}

}  // namespace

TEST(CampaignReport, CampaignWritesItAndItHoldsEverySection) {
  const fs::path dir = small_campaign_dir();
  ASSERT_TRUE(fs::exists(dir / "report.html")) << "write_outputs wrote no report";
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find("tmp"), std::string::npos) << e.path();
  const std::string html = slurp(dir / "report.html");
  EXPECT_EQ(html, iwdsim::report::build_campaign_report(dir));
  for (const char* id : {"table-campaign",
                         "table-points-driving",
                         "table-points-s2",
                         "table-points-cooling",
                         "fig-distributions",
                         "fig-heatmaps",
                         "fig-s2",
                         "fig-ci",
                         "chart-dist-average_speed_kmh",
                         "chart-dist-energy_kwh_per_km",
                         "chart-dist-peak_torque_nm",
                         "chart-dist-rms_torque_nm",
                         "chart-dist-max_motor_outlet_c",
                         "chart-dist-required_eps_cmin_wpk",
                         "chart-heatmap-0",
                         "chart-heatmap-1",
                         "chart-s2",
                         "chart-ci-average_speed_kmh",
                         "chart-ci-max_motor_outlet_c",
                         "chart-ci-energy_kwh_per_km"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // The header: plan, scenario, jobs, design keys, routes, handling maps.
  const json c = json::parse(slurp(dir / "campaign.json"));
  for (const std::string& s :
       {std::string("small-plan.yaml"), std::string("paper-8x8-soil.yaml"),
        std::string("4 (2 × 2)"), std::string("vehicle.gear.ratio"), std::string("seeds 1, 2"),
        std::string("handling maps measured</th><td class=\"text\">") + c["handling_maps"].dump()})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  // Each design point's row has its gear ratio and its mean average speed ± the CI half width.
  for (const auto& p : c["design_points"]) {
    const json& f = p["figures"]["average_speed_kmh"];
    const double mean = f["mean"].get<double>();
    const double hw = (f["ci95_high"].get<double>() - f["ci95_low"].get<double>()) / 2;
    // Four significant digits of a speed of tens of km/h: two decimals.
    ASSERT_TRUE(mean >= 10 && mean < 100) << mean;
    const std::string cell = fmt::format("{:.2f} ± {:.2f}", mean, hw);
    EXPECT_NE(html.find("<td>" + p["design"]["vehicle.gear.ratio"].get<std::string>() + "</td>"),
              std::string::npos);
    EXPECT_NE(html.find(cell), std::string::npos) << cell;
  }
}

TEST(CampaignReport, ChartsShowTheCampaignsOwnValues) {
  const fs::path dir = small_campaign_dir();
  const json data = report_data(slurp(dir / "report.html"));
  const json c = json::parse(slurp(dir / "campaign.json"));
  const auto& points = c["design_points"];
  ASSERT_EQ(data["points"].size(), points.size());

  // Distributions: each route's value of campaign.csv, in its design point's column.
  const auto rows = csv_cells(dir / "campaign.csv");
  ASSERT_EQ(rows.size(), 5u);  // header and 4 jobs
  const auto& header = rows[0];
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const auto dist = charts_of(data, "distribution");
  ASSERT_GE(dist.size(), 6u);
  for (const auto& d : dist) {
    const std::string column = d["id"].get<std::string>().substr(5);
    ASSERT_LT(col(column), header.size()) << column;
    std::vector<std::size_t> seen(points.size(), 0);
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const std::size_t p = std::stoul(rows[r][col("point")]);
      const json& v = d["values"][p][seen[p]++];
      const std::string cell = rows[r][col(column)];
      if (cell.empty()) {
        EXPECT_TRUE(v.is_null()) << column;
      } else {
        EXPECT_NEAR(v.get<double>(), std::stod(cell), 1e-5 * std::fabs(std::stod(cell))) << column;
      }
    }
    EXPECT_EQ(d["title"], c["figures"][column]) << column;
  }

  // Heat maps: one per design point, the cells summing to the campaign's operating points.
  const auto maps = charts_of(data, "heatmap");
  ASSERT_EQ(maps.size(), points.size());
  for (const auto& m : maps) {
    const json& h = points[m["point"].get<std::size_t>()]["operating_points_s"];
    double want = 0, got = 0;
    for (const auto& s : h["seconds"]) want += s.get<double>();
    for (const auto& cell : m["cells"]) got += cell[2].get<double>();
    EXPECT_GT(want, 0.0);
    EXPECT_NEAR(got, want, 1e-3 * want);
    EXPECT_NEAR(m["speed_max_rpm"].get<double>(),
                iwdsim::core::radps_to_rpm(h["speed_max_radps"].get<double>()), 1e-3);
    EXPECT_EQ(m["torque_max_nm"], h["torque_max_nm"]);
  }

  // S2: exactly the windows some route filled, each point's percentiles where it has values.
  const auto s2 = charts_of(data, "s2");
  ASSERT_EQ(s2.size(), 1u);
  std::vector<double> filled;
  for (double w : {10.0, 30.0, 60.0, 600.0, 1800.0}) {
    const std::string key = fmt::format("s2_{}s_rms_torque_nm", w);
    bool any = false;
    for (const auto& p : points) any = any || p["figures"][key]["n"].get<int>() > 0;
    if (any) filled.push_back(w);
  }
  ASSERT_FALSE(filled.empty());
  EXPECT_LT(filled.size(), 5u) << "300 m routes fill no 30 min window";
  EXPECT_EQ(s2[0]["windows_s"], json(filled));
  for (std::size_t p = 0; p < points.size(); ++p)
    for (const auto& row : s2[0]["points"][p]) {
      const std::string key = fmt::format("s2_{}s_rms_torque_nm", row[0].get<double>());
      const json& f = points[p]["figures"][key];
      EXPECT_GT(f["n"].get<int>(), 0);
      EXPECT_NEAR(row[2].get<double>(), f["p50"].get<double>(), 1e-4 * f["p50"].get<double>());
    }

  // CI half width against routes: campaign.json's series.
  const auto ci = charts_of(data, "ci");
  ASSERT_EQ(ci.size(), 3u);
  for (const auto& k : ci) {
    const std::string column = k["id"].get<std::string>().substr(3);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const json& by = points[p]["ci95_half_width_by_routes"];
      ASSERT_EQ(k["points"][p].size(), by["routes"].size()) << column;
      for (std::size_t i = 0; i < by["routes"].size(); ++i) {
        EXPECT_EQ(k["points"][p][i][0], by["routes"][i]);
        EXPECT_NEAR(k["points"][p][i][1].get<double>(), by[column][i].get<double>(),
                    1e-5 * by[column][i].get<double>() + 1e-12);
      }
    }
  }
}

TEST(CampaignReport, MakesNoNetworkReference) {
  const std::string html = slurp(small_campaign_dir() / "report.html");
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // CSP: the page fetches nothing
  const std::regex remote(R"((src|href)\s*=\s*["']?\s*(https?:)?//)", std::regex::icase);
  std::smatch m;
  EXPECT_FALSE(std::regex_search(html, m, remote)) << m.str();
  for (const char* ref : {"<script src", "<link", "@import", "url(http", "url(//"})
    EXPECT_EQ(html.find(ref), std::string::npos) << ref;
}

TEST(CampaignReport, IsTheSameBytesWhenBuiltTwice) {
  const fs::path dir = small_campaign_dir();
  const std::string a = iwdsim::report::build_campaign_report(dir);
  const std::string b = iwdsim::report::build_campaign_report(dir);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
  iwdsim::report::write_campaign_report(dir);
  EXPECT_EQ(slurp(dir / "report.html"), a);
}

TEST(CampaignReport, BadCampaignJsonIsInputErrorNamingTheFile) {
  const std::string truncated = slurp(small_campaign_dir() / "campaign.json").substr(0, 200);
  const std::string other = R"({"format": "iwdsim-summary", "figures": {}, "design_points": []})";
  const std::string shape = R"({"format": "iwdsim-campaign", "figures": {"a": "b"},
    "design_points": [{"design": {}, "figures": 3}]})";
  struct Case {
    std::string name;
    const std::string* text;
    std::string said;
  };
  for (const Case& k :
       {Case{"missing", nullptr, "campaign.json"}, Case{"truncated", &truncated, "malformed JSON"},
        Case{"other-format", &other, "iwdsim-campaign"}, Case{"other-shape", &shape, "figure"}}) {
    const fs::path dir = broken_copy(k.name, k.text);
    try {
      iwdsim::report::write_campaign_report(dir);
      ADD_FAILURE() << k.name << ": no error";
    } catch (const iwdsim::io::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find((dir / "campaign.json").string()), std::string::npos) << what;
      EXPECT_NE(what.find(k.said), std::string::npos) << k.name << ": " << what;
    }
    EXPECT_FALSE(fs::exists(dir / "report.html")) << k.name;
  }
}

TEST(CampaignReport, CampaignCsvWithoutAFiguresColumnIsInputError) {
  const std::string good = slurp(small_campaign_dir() / "campaign.json");
  const fs::path dir = broken_copy("csv-column", &good);
  std::string csv = slurp(dir / "campaign.csv");
  csv.replace(csv.find("average_speed_kmh"), 17, "average_speed_mph");
  std::ofstream(dir / "campaign.csv", std::ios::trunc) << csv;
  try {
    (void)iwdsim::report::build_campaign_report(dir);
    ADD_FAILURE() << "no error";
  } catch (const iwdsim::io::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "campaign.csv").string()), std::string::npos) << what;
    EXPECT_NE(what.find("average_speed_kmh"), std::string::npos) << what;
  }
}

TEST(CampaignReport, TheCommandRebuildsAMergedFolder) {
  // `iwdsim campaign merge` leaves campaign.json and campaign.csv without a campaign state: the
  // command rebuilds its report all the same, to the bytes of the campaign's own.
  const fs::path dir = iwdsim::testing::report_out_root() / "campaign-merged";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"campaign.json", "campaign.csv"})
    fs::copy_file(small_campaign_dir() / f, dir / f);
  const std::string cmd = std::string("'") + IWDSIM_EXE + "' report '" + dir.string() +
                          "' > /dev/null 2> '" + (dir / "err.txt").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "err.txt");
  EXPECT_EQ(slurp(dir / "report.html"), slurp(small_campaign_dir() / "report.html"));
}

TEST(CampaignReport, ACampaignCsvOfAnotherPlanIsRefused) {
  const std::string good = slurp(small_campaign_dir() / "campaign.json");
  const std::string key = json::parse(good)["design_keys"][0].get<std::string>();
  const std::string csv = slurp(small_campaign_dir() / "campaign.csv");
  const auto lines = [&] {
    std::vector<std::string> v;
    std::istringstream in(csv);
    for (std::string l; std::getline(in, l);) v.push_back(l + "\n");
    return v;
  }();
  ASSERT_EQ(lines.size(), 5u);
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l;
    return s;
  };
  // The first job's design value changed: row 2 is `0,0,VALUE,...`.
  std::vector<std::string> other_value = lines;
  const auto third = other_value[1].find(',', other_value[1].find(',') + 1);
  other_value[1].insert(third + 1, "9");
  std::vector<std::string> short_plan(lines.begin(), lines.end() - 1);
  std::vector<std::string> other_key = lines;
  other_key[0].replace(other_key[0].find(key), key.size(), "vehicle.mass_kg");
  std::vector<std::string> swapped = lines;
  std::swap(swapped[1], swapped[2]);
  struct Case {
    const char* name;
    std::string text, said;
  };
  for (const Case& c : {
           Case{"other-value", joined(other_value), "campaign.csv:2: found " + key + " = '9"},
           Case{"fewer-jobs", joined(short_plan),
                "campaign.csv: found 3 jobs (campaign.json has 4)"},
           Case{"other-key", joined(other_key),
                "campaign.csv:1: found no " + key + " column (a design key of campaign.json)"},
           Case{"job-order", joined(swapped), "campaign.csv:2: found job '1'; allowed job 0"},
       }) {
    const fs::path dir = broken_copy(std::string("plan-") + c.name, &good);
    std::ofstream(dir / "campaign.csv", std::ios::trunc) << c.text;
    try {
      (void)iwdsim::report::build_campaign_report(dir);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const iwdsim::io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.said), std::string::npos)
          << c.name << ": " << e.what();
    }
  }
}
