// `iwdsim road fit` (docs/interface.md, docs/routes.md "Fitting road statistics"): a route CSV
// fitted to a road file that `iwdsim route` accepts, the same bytes from the same input, no
// temporary left, and the check page written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using iwdsim::test::iwdsim;
using iwdsim::test::read_text;
using iwdsim::test::scratch;

TEST(CmdRoadFit, FitsARouteCsvIntoARoadFileThatRouteAccepts) {
  // 2 km of gravel, lags to 300 m (minimum length 1200 m), 10 check routes: a few s in Debug.
  const fs::path d = scratch("cmd_road_fit");
  const std::string csv = (d / "measured.csv").string(), yaml = (d / "fitted.yaml").string();
  ASSERT_EQ(iwdsim("route --road gravel --length-m 2000 --seed 5 -o " + csv, d).status, 0);
  const std::string fit = "road fit " + csv + " -o " + yaml +
                          " --surface gravel --max-lag-m 300 --check-routes 10 --name measured";
  const auto r = iwdsim(fit, d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("road fit: 1 file(s), 2000 m -> "), std::string::npos) << r.out;
  const std::string text = read_text(yaml);
  EXPECT_NE(text.find("name: measured\n"), std::string::npos);
  EXPECT_NE(text.find("marginal: empirical"), std::string::npos);
  EXPECT_NE(text.find("measured.csv (2000 m, sha256 "), std::string::npos) << text;
  EXPECT_NE(text.find("friction and resistance from preset gravel"), std::string::npos);
  const std::string page = read_text(d / "fitted.fit.html");
  EXPECT_NE(page.find("statistics inside the 2.5–97.5 % band"), std::string::npos);
  EXPECT_NE(page.find("<svg"), std::string::npos);
  // Nothing but the outputs beside them: written under temporary names and renamed.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string n = e.path().filename().string();
    EXPECT_EQ(n.find("tmp"), std::string::npos) << n;
    ++files;
  }
  EXPECT_EQ(files, 5);  // measured.csv, fitted.yaml, fitted.fit.html, stdout.txt, stderr.txt
  // The same input gives the same bytes.
  ASSERT_EQ(iwdsim(fit, d).status, 0);
  EXPECT_EQ(read_text(yaml), text);
  // The fitted file is a road file.
  const auto g = iwdsim(
      "route --road-file " + yaml + " --length-m 2000 -o " + (d / "generated.csv").string(), d);
  EXPECT_EQ(g.status, 0) << g.err;
  EXPECT_NE(g.out.find("route: road measured"), std::string::npos) << g.out;
}

TEST(CmdRoadFit, FlagsInsteadOfASurfacePreset) {
  const fs::path d = scratch("cmd_road_fit_flags");
  const std::string csv = (d / "m.csv").string(), yaml = (d / "f.yaml").string();
  ASSERT_EQ(iwdsim("route --road gravel --length-m 1300 -o " + csv, d).status, 0);
  const auto r = iwdsim("road fit " + csv + " -o " + yaml +
                            " --mu-min 0.3 --mu-max 0.5 --f-min 0.02 --f-max 0.03 --max-lag-m 300 "
                            "--check-routes 0",
                        d);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_text(yaml);
  EXPECT_NE(text.find("mu_min: 0.3\n  mu_max: 0.5\n"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(d / "f.fit.html"));
  // Without either: refused, nothing written.
  const auto bad = iwdsim("road fit " + csv + " -o " + (d / "g.yaml").string(), d);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--surface: found no --surface"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "g.yaml"));
}

}  // namespace
