// YAML reading (io/yaml_reader.hpp): overrides through lists, key lines of nested paths, and the
// generic reading of a parameter table.
#include <gtest/gtest.h>

#include <string>

#include "io/yaml_reader.hpp"

namespace iwdsim::io {
namespace {

TEST(YamlReader, OverrideWithAnIndexSetsAnItemOfAList) {
  Diagnostics diag;
  YamlFile y = load_yaml_string("axles:\n  - { x: 1 }\n  - { x: 2 }\n", "a.yaml", diag);
  apply_overrides(y.root, "", {{"axles.1.x", "5"}, {"axles.0", "{ x: 7 }"}}, diag);
  ASSERT_TRUE(diag.empty()) << diag.to_string();
  ASSERT_TRUE(y.root["axles"].IsSequence());
  EXPECT_EQ(y.root["axles"][0]["x"].as<double>(), 7.0);
  EXPECT_EQ(y.root["axles"][1]["x"].as<double>(), 5.0);
}

TEST(YamlReader, LineOfANestedKeyPath) {
  Diagnostics diag;
  const YamlFile y = load_yaml_string(
      "name: x\nmotor:\n  loss:\n    k_c: 1\naxles:\n  - { a: 1 }\n  - { a: 2,\n      b: 3 }\n",
      "a.yaml", diag);
  const MapReader m(y.root, y.name, "", diag);
  EXPECT_EQ(m.line_of_path("motor.loss.k_c"), 4);
  EXPECT_EQ(m.line_of_path("motor.loss.nothing"), 3);  // the deepest key that is there
  EXPECT_EQ(m.line_of_path("axles[1].b"), 8);
  EXPECT_EQ(m.line_of_path("axles"), 5);
}

struct Def {
  double length_m = 2.0;
  double speed_mps = 1.0;
  int count = 3;
  bool on = false;
};

const core::ParamTable<Def>& def_params() {
  static const core::ParamTable<Def> t = {
      {.key = "length_m",
       .unit = "m",
       .member = &Def::length_m,
       .range = core::Range::positive(),
       .required = true},
      {.key = "speed_kmh",
       .unit = "km/h",
       .member = &Def::speed_mps,
       .range = core::Range::closed(0, 100),
       .scale = {1.0, 3.6}},
      {.key = "count", .unit = "-", .member = &Def::count, .range = core::Range::closed(1, 9)},
      {.key = "on", .unit = "-", .member = &Def::on},
  };
  return t;
}

TEST(YamlReader, ReadFieldsTakesRangesUnitsAndDefaultsFromTheTable) {
  Diagnostics diag;
  const YamlFile y = load_yaml_string("length_m: 4\nspeed_kmh: 36\non: true\n", "a.yaml", diag);
  MapReader m(y.root, y.name, "", diag);
  Def d;
  read_fields(m, def_params(), d);
  m.finish();
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_EQ(d.length_m, 4.0);
  EXPECT_EQ(d.speed_mps, 36.0 / 3.6);
  EXPECT_EQ(d.count, 3);  // absent: the default stays
  EXPECT_TRUE(d.on);

  Diagnostics bad;
  const YamlFile z = load_yaml_string("speed_kmh: 120\ncount: 0\n", "b.yaml", bad);
  MapReader n(z.root, z.name, "", bad);
  Def e;
  read_fields(n, def_params(), e);
  ASSERT_EQ(bad.items().size(), 3u) << bad.to_string();
  EXPECT_EQ(bad.items()[0].to_string(),
            "error: b.yaml:1: length_m: found no value (missing key); allowed a number > 0");
  EXPECT_EQ(bad.items()[1].to_string(),
            "error: b.yaml:1: speed_kmh: found 120; allowed a number in [0, 100]");
  EXPECT_EQ(bad.items()[2].to_string(),
            "error: b.yaml:2: count: found '0'; allowed a whole number in [1, 9]");
  EXPECT_EQ(e.speed_mps, 1.0);  // a refused value leaves the default
}

}  // namespace
}  // namespace iwdsim::io
