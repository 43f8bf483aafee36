// OpenDRIVE files as routes (docs/routes.md, "Importing OpenDRIVE"): the round trip through
// iwdsim's own export, elevation and superelevation against hand values, chains through links and
// junctions (reversed roads, ambiguity, loops), the refusals at their lines, the geoReference
// through PROJ, and the shipped public sample roads (roads/opendrive/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <string>

#include "io/opendrive_file.hpp"
#include "io/road_file.hpp"
#include "io/route_export.hpp"
#include "io/scenario.hpp"
#include "road/route_geometry.hpp"
#include "road/statistical_route.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test_opendrive_file";
  fs::create_directories(d);
  return d;
}

const RequestPlace kWhere{"scenario.yaml", "route.opendrive.road", 7};

OpenDriveRequest request(std::vector<std::string> roads, int lane = 0) {
  OpenDriveRequest r;
  r.shown = "t.xodr";
  r.roads = std::move(roads);
  r.lane = lane;
  return r;
}

std::optional<OpenDriveImport> import(const std::string& text, const OpenDriveRequest& req,
                                      Diagnostics& diag) {
  return read_opendrive_text(text, req, kWhere, diag);
}

// A straight road of `len` m along +x with the given link and profile elements.
std::string road_xml(const std::string& id, double len, const std::string& link,
                     const std::string& extra = "", const std::string& junction = "-1",
                     double x0 = 0.0) {
  return "<road id=\"" + id + "\" length=\"" + std::to_string(len) + "\" junction=\"" + junction +
         "\">\n<link>" + link + "</link>\n<planView><geometry s=\"0\" x=\"" + std::to_string(x0) +
         "\" y=\"0\" hdg=\"0\" length=\"" + std::to_string(len) +
         "\"><line/></geometry></planView>\n" + extra +
         "<lanes><laneSection s=\"0\"><right><lane id=\"-1\" type=\"driving\"><width sOffset=\"0\" "
         "a=\"3.5\" b=\"0\" c=\"0\" d=\"0\"/></lane></right><left><lane id=\"1\" type=\"driving\">"
         "<width sOffset=\"0\" a=\"3.25\" b=\"0\" c=\"0\" d=\"0\"/></lane></left></laneSection>"
         "</lanes>\n</road>\n";
}

std::string doc(const std::string& body, const std::string& header = "<header/>") {
  return "<?xml version=\"1.0\"?>\n<OpenDRIVE>\n" + header + "\n" + body + "</OpenDRIVE>\n";
}

TEST(OpenDriveFile, RoundTripOfTheOwnExportGivesTheRoute) {
  Diagnostics d;
  const road::RoadDef def = load_road("gravel", ".", d);  // curves and grades
  ASSERT_TRUE(d.empty()) << d.to_string();
  const double len = 1500.0;
  const road::StatisticalRoute route(def, 3, len);
  road::RouteGeometry geo(route);
  const fs::path file = temp_dir() / "round.xodr";
  const XodrFit fit = write_route_xodr(file, route, geo, len, {def.surface, def.lane_width_m});
  OpenDriveRequest req = request({"1"}, 0);
  req.file = file;
  const auto back = read_opendrive(req, kWhere, d);
  ASSERT_TRUE(back) << d.to_string();
  EXPECT_NEAR(back->route->length_m(), len, 1e-9);
  road::RouteGeometry a(route), b(*back->route);
  double dpos = 0.0, dgrade = 0.0, dk = 0.0;
  for (double s = 0.0; s <= len; s += 1.0) {
    const road::PlanPoint p = a.at(s), q = b.at(s);
    dpos = std::max(dpos, std::hypot(p.x_m - q.x_m, p.y_m - q.y_m));
    dgrade = std::max(dgrade, std::abs(route.at(s).grade - back->route->at(s).grade));
    dk = std::max(dk, std::abs(route.at(s).curvature_per_m - back->route->at(s).curvature_per_m));
  }
  std::printf(
      "round trip over %g m: position %.3g m (the export's own fit: %.3g m, bound %g m), "
      "grade %.3g, curvature %.3g 1/m\n",
      len, dpos, fit.max_position_error_m, fit.tolerance_m, dgrade, dk);
  // The export's records are fitted within 0.02 m of the centre line; read back, the route keeps
  // that bound (its curvature differs where the fit's linear curvature does).
  EXPECT_LT(dpos, 0.02);
  EXPECT_LT(dpos, fit.max_position_error_m + 2e-3);  // the import adds about 2e-4 m
  EXPECT_LT(dgrade, 1e-3);
  // The lane: lane −1 of the export is 3.5 m wide (the soil road's lane_width_m).
  req.lane = -1;
  const auto lane = read_opendrive(req, kWhere, d);
  ASSERT_TRUE(lane) << d.to_string();
  EXPECT_NEAR(lane->mean_lane_width_m, def.lane_width_m, 1e-12);
}

TEST(OpenDriveFile, ElevationAndSuperelevationGiveGradeAndBank) {
  // z = 1 + 0.02 s + 0.001 s² − 1e-6 s³ → grade 0.02 + 0.002 s − 3e-6 s²;
  // φ = 0.05 + 0.001 s (from s = 0), then 0.1 − 0.0005 (s − 50) from s = 50.
  const std::string prof =
      "<elevationProfile><elevation s=\"0\" a=\"1\" b=\"0.02\" c=\"0.001\" d=\"-1e-6\"/>"
      "</elevationProfile><lateralProfile><superelevation s=\"0\" a=\"0.05\" b=\"0.001\" c=\"0\" "
      "d=\"0\"/><superelevation s=\"50\" a=\"0.1\" b=\"-0.0005\" c=\"0\" d=\"0\"/>"
      "</lateralProfile>\n";
  Diagnostics d;
  const auto r = import(doc(road_xml("7", 100, "", prof)), request({"7"}), d);
  ASSERT_TRUE(r) << d.to_string();
  double worst = 0.0;
  for (double s : {0.0, 10.0, 30.0, 49.5, 50.0, 80.0, 100.0}) {
    const core::RoadPoint p = r->route->at(s);
    const double grade = 0.02 + 0.002 * s - 3e-6 * s * s;
    const double bank = s < 50 ? 0.05 + 0.001 * s : 0.1 - 0.0005 * (s - 50);
    worst = std::max({worst, std::abs(p.grade - grade), std::abs(p.bank_rad - bank)});
  }
  std::printf("elevation/superelevation residual %.3g\n", worst);
  EXPECT_LT(worst, 1e-12);
  // Lane −1 of a straight road: the same values, and its 3.5 m width.
  const auto lane = import(doc(road_xml("7", 100, "", prof)), request({"7"}, -1), d);
  ASSERT_TRUE(lane) << d.to_string();
  EXPECT_NEAR(lane->route->at(30).grade, 0.02 + 0.06 - 3e-6 * 900, 1e-12);
  EXPECT_NEAR(lane->mean_lane_width_m, 3.5, 1e-12);
  EXPECT_NEAR(lane->route->widths().road_width_at(30), 6.75, 1e-12);
}

TEST(OpenDriveFile, ContactPointEndReversesTheNextRoad) {
  // Road 1 (0..100 m) meets road 2 at road 2's end: road 2 is driven from its end to its start,
  // its grade and bank turned; lane −1 of the route is lane 1 of road 2 (3.25 m wide).
  const std::string two =
      "<elevationProfile><elevation s=\"0\" a=\"0\" b=\"0.03\" c=\"0\" d=\"0\"/></elevationProfile>"
      "<lateralProfile><superelevation s=\"0\" a=\"0.04\" b=\"0\" c=\"0\" "
      "d=\"0\"/></lateralProfile>";
  const std::string text = doc(
      road_xml("1", 100, "<successor elementType=\"road\" elementId=\"2\" contactPoint=\"end\"/>") +
      road_xml("2", 50, "<successor elementType=\"road\" elementId=\"1\" contactPoint=\"end\"/>",
               two));
  Diagnostics d;
  const auto r = import(text, request({"1", "2"}, -1), d);
  ASSERT_TRUE(r) << d.to_string();
  EXPECT_NEAR(r->route->length_m(), 150.0, 1e-9);
  EXPECT_NEAR(r->route->at(120).grade, -0.03, 1e-12);
  EXPECT_NEAR(r->route->at(120).bank_rad, -0.04, 1e-12);
  EXPECT_NEAR(r->route->widths().lane_width_at(120), 3.25, 1e-12);
  EXPECT_NEAR(r->route->widths().lane_width_at(20), 3.5, 1e-12);
  EXPECT_EQ(r->description.find("roads 1 -> 2, lane -1"), r->description.find("roads 1"));
}

// Road 1 ends in junction J; connecting roads 10 (and 11) lead to road 2.
std::string junction_doc(bool second_connection) {
  const std::string in = "<successor elementType=\"junction\" elementId=\"J\"/>";
  std::string body =
      road_xml("1", 100, in) +
      road_xml("2", 80, "<predecessor elementType=\"junction\" elementId=\"J\"/>") +
      road_xml("10", 20,
               "<predecessor elementType=\"road\" elementId=\"1\" contactPoint=\"end\"/>"
               "<successor elementType=\"road\" elementId=\"2\" contactPoint=\"start\"/>",
               "", "J");
  std::string j =
      "<junction id=\"J\">\n<connection id=\"0\" incomingRoad=\"1\" connectingRoad=\"10\" "
      "contactPoint=\"start\"/>\n";
  if (second_connection) {
    body += road_xml("11", 25,
                     "<predecessor elementType=\"road\" elementId=\"1\" contactPoint=\"end\"/>"
                     "<successor elementType=\"road\" elementId=\"2\" contactPoint=\"start\"/>",
                     "", "J");
    j += "<connection id=\"1\" incomingRoad=\"1\" connectingRoad=\"11\" contactPoint=\"start\"/>\n";
  }
  return doc(body + j + "</junction>\n");
}

TEST(OpenDriveFile, ChainThroughAJunctionTakesItsConnectingRoad) {
  Diagnostics d;
  const auto r = import(junction_doc(false), request({"1", "2"}), d);
  ASSERT_TRUE(r) << d.to_string();
  EXPECT_EQ(r->chain, (std::vector<std::string>{"1", "10", "2"}));
  EXPECT_NEAR(r->route->length_m(), 200.0, 1e-9);
  // With two connections the chain is ambiguous, unless it names the connecting road.
  Diagnostics amb;
  EXPECT_FALSE(import(junction_doc(true), request({"1", "2"}), amb));
  ASSERT_EQ(amb.items().size(), 1u) << amb.to_string();
  const std::string msg = amb.items()[0].to_string();
  std::printf("%s\n", msg.c_str());
  EXPECT_NE(msg.find("ambiguous junction: connecting roads '10', '11'"), std::string::npos);
  Diagnostics named;
  const auto n = import(junction_doc(true), request({"1", "11", "2"}), named);
  ASSERT_TRUE(n) << named.to_string();
  EXPECT_NEAR(n->route->length_m(), 205.0, 1e-9);
}

TEST(OpenDriveFile, RefusalsAreLocated) {
  auto first = [](const std::string& text, const OpenDriveRequest& req) {
    Diagnostics d;
    EXPECT_FALSE(import(text, req, d));
    return d.empty() ? std::string("(none)") : d.items()[0].to_string();
  };
  auto has = [](const std::string& msg, const std::string& part) {
    EXPECT_NE(msg.find(part), std::string::npos) << msg;
  };
  has(first("<OpenDRIVE><road id=\"1\" length=\"5\"></OpenDRIVE>\n", request({"1"})), "t.xodr:1:");
  has(first("<OpenDRIVE>\n<road id=\"1\" length=\"5\">\n</OpenDRIVE>\n", request({"1"})),
      "malformed XML");
  std::string spiral = doc(road_xml("1", 100, ""));
  spiral.replace(spiral.find("<line/>"), 7, "<clothoid/>");
  has(first(spiral, request({"1"})),
      "t.xodr:6: road[id=1].planView.geometry: found unknown geometry type 'clothoid'; allowed one "
      "of line, arc, spiral, poly3, paramPoly3");
  has(first(doc(road_xml("1", 100, "")), request({"9"})),
      "scenario.yaml:7: route.opendrive.road: found road '9', which t.xodr does not have");
  has(first(doc(road_xml("1", 100, "")), request({"1"}, -2)),
      "no lane -2 with width records in the section at s = 0");
  has(first(doc(road_xml("1", 100, ""),
                "<header><geoReference><![CDATA[+proj=nonsense +foo]]></geoReference></header>"),
            request({"1"})),
      "t.xodr:3: header.geoReference: found '+proj=nonsense +foo', which PROJ refuses");
  // A loop: road 1's successor is road 2, whose successor is road 1 again.
  const std::string loop =
      doc(road_xml("1", 10,
                   "<successor elementType=\"road\" elementId=\"2\" contactPoint=\"start\"/>") +
          road_xml("2", 10,
                   "<successor elementType=\"road\" elementId=\"1\" contactPoint=\"start\"/>"));
  has(first(loop, request({"1", "2", "1"})), "a junction loop: road '1' comes again (1 -> 2 -> 1)");
  has(first(doc(road_xml("1", 10, "")), request({"1", "2"})), "road '2', which t.xodr");
}

TEST(OpenDriveFile, GeoReferenceIsKeptInTheDescription) {
  Diagnostics d;
  const auto r = import(doc(road_xml("1", 100, ""),
                            "<header><geoReference><![CDATA[+proj=utm +zone=32 +ellps=GRS80 "
                            "+units=m +no_defs]]></geoReference></header>"),
                        request({"1"}), d);
  ASSERT_TRUE(r) << d.to_string();
  EXPECT_EQ(r->geo_reference, "+proj=utm +zone=32 +ellps=GRS80 +units=m +no_defs");
  EXPECT_NE(r->description.find("geoReference +proj=utm +zone=32"), std::string::npos);
}

// The public sample roads (roads/opendrive/, each with its SOURCE.md): finite values, and the
// length of the reference line the sum of the chosen roads' lengths.
TEST(OpenDriveFile, ShippedSampleRoadsImport) {
  const fs::path dir = fs::path(IWDSIM_SOURCE_DIR) / "roads" / "opendrive";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".xodr") continue;
    ++files;
    pugi::xml_document x;
    ASSERT_TRUE(x.load_file(entry.path().c_str()));
    double sum = 0.0;
    std::vector<std::string> ids;
    for (auto rd : x.child("OpenDRIVE").children("road"))
      if (std::string(rd.attribute("junction").as_string("-1")) == "-1" && ids.empty()) {
        ids.push_back(rd.attribute("id").as_string());
        sum += rd.attribute("length").as_double();
      }
    for (int lane : {0, -1}) {
      OpenDriveRequest req = request(ids, lane);
      req.file = entry.path();
      req.shown = entry.path().filename().string();
      Diagnostics d;
      const auto r = read_opendrive(req, kWhere, d);
      ASSERT_TRUE(r) << entry.path() << "\n" << d.to_string();
      for (const core::RoadPoint& p : r->route->table().points())
        ASSERT_TRUE(std::isfinite(p.curvature_per_m + p.grade + p.bank_rad + p.mu + p.f));
      std::printf("%s lane %d: %.6f m (roads %.6f m), %s\n", req.shown.c_str(), lane,
                  r->route->length_m(), sum, r->description.c_str());
      if (lane == 0)
        EXPECT_NEAR(r->route->length_m(), sum, 1e-6);
      else
        EXPECT_NEAR(r->route->length_m(), sum, 0.05 * sum);
      if (req.shown == "crest-curve.xodr" && lane == 0) {
        // The crest's records rise 6 m from s = 200 m to s = 270 m (a = 6 at 270 m).
        double z = 0.0;
        for (double s = 0.0; s < 270.0; s += 0.5)
          z += 0.25 * (r->route->at(s).grade + r->route->at(s + 0.5).grade);
        std::printf("crest: z(270 m) from the grade %.6f m (6 m)\n", z);
        EXPECT_NEAR(z, 6.0, 1e-3);
      }
    }
  }
  EXPECT_GE(files, 2);
}

TEST(OpenDriveFile, ScenarioRouteKeyReadsTheFile) {
  const fs::path dir = temp_dir();
  {
    std::ofstream(dir / "s.xodr") << doc(road_xml("1", 200, ""));
    std::ofstream(dir / "s.yaml")
        << "vehicle: " << (fs::path(IWDSIM_SOURCE_DIR) / "vehicles" / "truck-4x4.yaml").string()
        << "\nroute: { opendrive: { file: s.xodr, road: 1, surface: gravel, f: 0.03 } }\n"
           "driver: { type: open_loop, h: [[0, 0.5]] }\nstop: { time_s: 1 }\n";
  }
  const Scenario s = load_scenario(dir / "s.yaml", {});
  ASSERT_TRUE(s.route);
  EXPECT_NEAR(s.route->length_m(), 200.0, 1e-9);
  EXPECT_NEAR(s.lane_width_m, 3.5, 1e-12);
  EXPECT_EQ(s.road_surface, "gravel");
  // gravel: μ uniform on [0.4, 0.7], mean 0.55; f given.
  EXPECT_NEAR(s.route->at(10).mu, 0.55, 1e-12);
  EXPECT_NEAR(s.route->at(10).f, 0.03, 1e-15);
  EXPECT_NE(s.route_description.find("opendrive s.xodr, road 1, lane -1"), std::string::npos)
      << s.route_description;
}

}  // namespace
}  // namespace iwdsim::io
