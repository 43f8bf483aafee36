// GPS tracks (docs/routes.md §8) against independent truth: lengths against PROJ's geodesics
// (geod_inverse) and an ellipsoidal meridian arc computed here by quadrature; tracks that are
// valid but awkward (duplicates, time gaps, several segments, the antimeridian) import as their
// plain twins; every refusal of the reader at its file and line; the shipped real tracks.
#include <geodesic.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "io/gps_track.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

constexpr double kA = 6378137.0, kF = 1 / 298.257223563;  // WGS 84
constexpr double kDeg = std::numbers::pi / 180.0;

struct LatLon {
  double lat, lon, ele = 0.0;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "gps";
  fs::create_directories(dir);
  return dir / name;
}

// GPX 1.1 text of `pts`, one <trkseg> per `per_segment` points, optional times with a gap.
std::string gpx(const std::vector<LatLon>& pts, std::size_t per_segment = 0, bool times = false) {
  std::string t =
      "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
      "xmlns=\"http://www.topografix.com/GPX/1/1\">\n<trk><trkseg>\n";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (per_segment && i > 0 && i % per_segment == 0) t += "</trkseg><trkseg>\n";
    char buf[256];
    std::snprintf(buf, sizeof buf, "<trkpt lat=\"%.12f\" lon=\"%.12f\"><ele>%.4f</ele>", pts[i].lat,
                  pts[i].lon, pts[i].ele);
    t += buf;
    if (times)  // one point a second, and a gap of three hours in the middle
      t += "<time>2024-05-01T" + std::string(i < pts.size() / 2 ? "08" : "11") + ":00:00Z</time>";
    t += "</trkpt>\n";
  }
  return t + "</trkseg></trk>\n</gpx>\n";
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

double geodesic_sum(const std::vector<LatLon>& pts) {
  geod_geodesic g;
  geod_init(&g, kA, kF);
  double sum = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    double s12 = 0, a1 = 0, a2 = 0;
    geod_inverse(&g, pts[i - 1].lat, pts[i - 1].lon, pts[i].lat, pts[i].lon, &s12, &a1, &a2);
    sum += s12;
  }
  return sum;
}

// Meridian arc from φ1 to φ2 [deg]: ∫ a(1 − e²)/(1 − e² sin²φ)^{3/2} dφ by Simpson's rule.
double meridian_arc(double lat1, double lat2) {
  const double e2 = kF * (2 - kF);
  const int n = 4000;
  const double h = (lat2 - lat1) * kDeg / n;
  auto m = [&](double phi) {
    return kA * (1 - e2) / std::pow(1 - e2 * std::sin(phi) * std::sin(phi), 1.5);
  };
  double sum = m(lat1 * kDeg) + m(lat2 * kDeg);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * m(lat1 * kDeg + i * h);
  return sum * h / 3;
}

road::SmoothingParams grid() {
  road::SmoothingParams p;
  p.step_m = 0.5;
  return p;
}

GpsRoute import(const fs::path& file, road::SmoothingParams p = grid()) {
  Diagnostics diag;
  GpsRoute r = import_gps_route(file, p, 0.7, 0.02, diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  return r;
}

// A meridian from 45° to 45.1° N, a point every 0.0001° (about 11 m): the route's length
// against the sum of geodesics and against the meridian arc.
TEST(GpsTrack, MeridianLengthAgainstGeodesicsAndArc) {
  std::vector<LatLon> pts;
  for (int i = 0; i <= 1000; ++i) pts.push_back({45.0 + 1e-4 * i, 7.5, 300.0});
  const GpsRoute r = import(write("meridian.gpx", gpx(pts)));
  ASSERT_TRUE(r.route);
  const double geo = geodesic_sum(pts), arc = meridian_arc(45.0, 45.1);
  std::printf("length %.4f m, raw %.4f m; geodesics %.4f m (%.2e), meridian arc %.4f m (%.2e)\n",
              r.route->length_m(), r.track.raw_length_m, geo, r.route->length_m() / geo - 1, arc,
              r.route->length_m() / arc - 1);
  EXPECT_NEAR(r.route->length_m() / geo, 1.0, 1e-3);
  EXPECT_NEAR(r.route->length_m() / arc, 1.0, 1e-3);
  EXPECT_NEAR(geo / arc, 1.0, 1e-9);  // the test's own two truths agree
  EXPECT_NEAR(r.route->at(500).curvature_per_m, 0.0, 1e-6);
}

// A noise-free closed track: a geodesic circle of radius 2 km (its curvature 1/2000 1/m within
// 1e-9 on the ellipsoid) traced by geodesic points.
TEST(GpsTrack, CurvedTrackLengthAgainstGeodesics) {
  geod_geodesic g;
  geod_init(&g, kA, kF);
  std::vector<LatLon> pts;
  // Points every 1.6 m: with chords of 6.3 m the 40 m window's curvature of the polygon is 0.3 %
  // below the circle's (measured); at 1.6 m, 1e-5.
  for (int i = 0; i <= 8000; ++i) {  // centre (52°, 13°), radius 2 km
    double lat = 0, lon = 0, az = 0;
    geod_direct(&g, 52.0, 13.0, 360.0 * i / 8000, 2000.0, &lat, &lon, &az);
    pts.push_back({lat, lon, 40.0});
  }
  const GpsRoute r = import(write("circle.gpx", gpx(pts)));
  ASSERT_TRUE(r.route);
  const double geo = geodesic_sum(pts);
  const double k = r.route->at(0.5 * r.route->length_m()).curvature_per_m;
  std::printf("length %.3f m, geodesics %.3f m (%.2e); curvature %.6g 1/m (1/2000 = 5e-4)\n",
              r.route->length_m(), geo, r.route->length_m() / geo - 1, k);
  EXPECT_NEAR(r.route->length_m() / geo, 1.0, 1e-3);
  // Azimuths clockwise from north: clockwise seen from above, turning right, k < 0. A geodesic
  // circle's geodesic curvature is cot(σ)/R_earth-ish ≈ 1/2000 within 1e-3.
  EXPECT_NEAR(k, -1.0 / 2000.0, 1e-3 / 2000.0);
}

// The same track with time gaps, repeated points, several segments, or as CSV imports to the
// same route; across the antimeridian as along the prime meridian.
TEST(GpsTrack, AwkwardButValidTracksImportAsTheirPlainTwins) {
  std::vector<LatLon> pts, dup;
  for (int i = 0; i <= 400; ++i) {
    const LatLon p{-33.0 + 2e-4 * i + 1e-6 * i * i / 400, 151.0 + 1e-4 * i, 10.0 + 0.02 * i};
    pts.push_back(p);
    dup.push_back(p);
    if (i % 50 == 7) dup.insert(dup.end(), 3, p);
  }
  const GpsRoute plain = import(write("plain.gpx", gpx(pts)));
  ASSERT_TRUE(plain.route);
  std::string csv = " Latitude ,longitude,ELEVATION,time\n";
  for (const LatLon& p : pts) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.12f,%.12f,%.4f,2024-05-01T08:00:00Z\n", p.lat, p.lon, p.ele);
    csv += buf;
  }
  const struct {
    const char* name;
    std::string text;
  } twins[] = {{"gaps.gpx", gpx(pts, 0, true)},
               {"dup.gpx", gpx(dup)},
               {"segments.gpx", gpx(pts, 37)},
               {"track.csv", csv}};
  for (const auto& t : twins) {
    const GpsRoute r = import(write(t.name, t.text));
    ASSERT_TRUE(r.route) << t.name;
    const double dl = r.route->length_m() - plain.route->length_m();
    double dk = 0;
    for (double s = 0; s < plain.route->length_m(); s += 10)
      dk = std::max(dk,
                    std::abs(r.route->at(s).curvature_per_m - plain.route->at(s).curvature_per_m));
    std::printf("%-13s length %+.3g m, max curvature difference %.3g 1/m\n", t.name, dl, dk);
    EXPECT_NEAR(dl, 0.0, 1e-6) << t.name;
    EXPECT_LT(dk, 1e-9) << t.name;
  }
  // Across the antimeridian on the equator (a geodesic: k = 0), against the same track across
  // the prime meridian.
  std::vector<LatLon> east, zero;
  for (int i = -200; i <= 200; ++i) {
    const double lon = 1e-4 * i;
    east.push_back({0.0, lon > 0.0 ? lon - 180.0 : lon + 180.0, 5.0});
    zero.push_back({0.0, lon, 5.0});
  }
  const GpsRoute a = import(write("antimeridian.gpx", gpx(east)));
  const GpsRoute b = import(write("prime.gpx", gpx(zero)));
  ASSERT_TRUE(a.route && b.route);
  const double geo = geodesic_sum(east);
  std::printf("antimeridian: length %.4f m, prime meridian %.4f m, geodesics %.4f m\n",
              a.route->length_m(), b.route->length_m(), geo);
  EXPECT_NEAR(a.route->length_m(), b.route->length_m(), 1e-6);
  EXPECT_NEAR(a.route->length_m() / geo, 1.0, 1e-3);
  EXPECT_NEAR(a.route->at(2000).curvature_per_m, 0.0, 1e-9);
}

// Every refusal of the reader names the file and the line of the offending point.
TEST(GpsTrack, RefusalsAtFileAndLine) {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<gpx version=\"1.0\">\n<trk><trkseg>\n"
      "<trkpt lat=\"45\" lon=\"7\"><ele>100</ele></trkpt>\n";
  const std::string tail = "</trkseg></trk>\n</gpx>\n";
  const struct {
    const char* name;
    std::string text;
    std::string expect;
  } cases[] = {
      {"noele.gpx", head + "<trkpt lat=\"45.001\" lon=\"7\"></trkpt>\n" + tail,
       "noele.gpx:5: ele: found no <ele> (elevation)"},
      {"nanele.gpx", head + "<trkpt lat=\"45.001\" lon=\"7\"><ele>nan</ele></trkpt>\n" + tail,
       "nanele.gpx:5: ele: found nan; allowed a finite elevation [m]"},
      {"single.gpx", head + tail, "single.gpx:2: found a single point"},
      {"zero.gpx", head + "<trkpt lat=\"45\" lon=\"7\"><ele>101</ele></trkpt>\n" + tail,
       "zero.gpx:4: found a track 0 m long in plan; allowed a track 1 m (two steps of the road "
       "grid) to 2000 km long"},
      {"broken.gpx", head + "<trkpt lat=\"45.001\" lon=\"7\"><ele>100</trkpt>\n" + tail,
       "broken.gpx:5: found malformed XML"},
      {"lat.gpx", head + "<trkpt lat=\"95\" lon=\"7\"><ele>100</ele></trkpt>\n" + tail,
       "lat.gpx:5: lat: found 95; allowed a latitude in [-90, 90] degrees"},
      {"lon.gpx", head + "<trkpt lat=\"45\" lon=\"-181\"><ele>100</ele></trkpt>\n" + tail,
       "lon.gpx:5: lon: found -181; allowed a longitude in [-180, 180] degrees"},
      {"nolat.csv", "lon,ele\n7,100\n7.001,100\n", "nolat.csv:1: found no latitude"},
      {"text.csv", "lat,lon,ele\n45,7,100\n45.001,7,high\n", "text.csv:3: ele: found no number"},
  };
  for (const auto& c : cases) {
    Diagnostics diag;
    const GpsRoute r = import_gps_route(write(c.name, c.text), grid(), 0.7, 0.02, diag);
    EXPECT_FALSE(r.route) << c.name;
    EXPECT_NE(diag.to_string().find(c.expect), std::string::npos)
        << c.name << ": " << diag.to_string();
  }
}

// One point more than io::kMaxTrackPoints is refused at the line of that point.
TEST(GpsTrack, TooManyPoints) {
  const fs::path p = scratch("many.csv");
  {
    std::ofstream out(p);
    out << "lat,lon,ele\n";
    for (std::size_t i = 0; i <= kMaxTrackPoints; ++i) out << "0,0,0\n";
  }
  Diagnostics diag;
  EXPECT_TRUE(read_gps_track(p, diag).empty());
  const std::string want = "many.csv:1000002: found more than 1000000 points";
  EXPECT_NE(diag.to_string().find(want), std::string::npos) << diag.to_string();
  fs::remove(p);
}

// The shipped real tracks (roads/gps/SOURCE.md): each imports; the plane polyline's length
// agrees with the geodesics between the same points; smoothing shortens the noisy track.
TEST(GpsTrack, ShippedRealTracks) {
  for (const char* name : {"strava-morning-ride.gpx", "tomtom-running.gpx"}) {
    const fs::path file = fs::path(IWDSIM_SOURCE_DIR) / "roads" / "gps" / name;
    Diagnostics diag;
    const std::vector<GpsPoint> raw = read_gps_track(file, diag);
    ASSERT_TRUE(diag.empty()) << diag.to_string();
    std::vector<LatLon> pts;
    for (const GpsPoint& p : raw) pts.push_back({p.lat_deg, p.lon_deg, p.ele_m});
    const GpsRoute r = import(file);
    ASSERT_TRUE(r.route) << name;
    const double geo = geodesic_sum(pts);
    std::printf(
        "%s: %zu points, raw %.1f m (geodesics %.1f m, %.2e), smoothed %.1f m, gain %.1f m\n", name,
        r.points, r.track.raw_length_m, geo, r.track.raw_length_m / geo - 1, r.route->length_m(),
        r.track.gain_m);
    EXPECT_NEAR(r.track.raw_length_m / geo, 1.0, 1e-3) << name;
    EXPECT_LT(r.route->length_m(), r.track.raw_length_m) << name;
    EXPECT_GT(r.route->length_m(), 0.9 * r.track.raw_length_m) << name;
  }
}

}  // namespace
}  // namespace iwdsim::io
