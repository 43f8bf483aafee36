// Input limits and YAML structure checks (docs/interface.md, "Errors"): regular files only, YAML
// of at most 4 MiB, 200 000 nodes and 64 levels of nesting, no key twice in a mapping, one
// document per file; CSV streamed, at most 10^7 rows and lines of 1 MiB. Each refusal is one
// located line.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "io/input_file.hpp"
#include "io/yaml_reader.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / ("limits-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct YamlCase {
  const char* name;
  std::string text;
  std::vector<std::string> expect;  // substrings of the one diagnostic line
};

TEST(InputLimits, YamlStructureProblemsAreLocatedLines) {
  // An alias counts as the nodes it stands for: 10 levels of 10 aliases stand for 10^10 nodes.
  std::string bomb = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 10; ++i)
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" +
            repeat("*a" + std::to_string(i - 1) + ", ", 9) + "*a" + std::to_string(i - 1) + "]\n";
  const std::vector<YamlCase> cases = {
      {"million-items",
       "list:\n" + repeat("  - 1\n", 300000),
       {"a.yaml:199999:", "found more than 200000 YAML nodes", "allowed at most 200000 nodes"}},
      {"deep-flow",
       repeat("[", 100000) + repeat("]", 100000),
       {"a.yaml:1:", "nested 65 deep", "allowed nesting at most 64 deep"}},
      {"deep-block",
       [] {
         std::string s;
         for (int i = 0; i < 80; ++i) s += std::string(2 * i, ' ') + "k:\n";
         return s;
       }(),
       {"a.yaml:65:", "nested 65 deep", "at most 64"}},
      {"alias-bomb", bomb, {"a.yaml:", "more than 200000 YAML nodes"}},
      {"duplicate-top",
       "name: x\nmass_kg: 1\nother: 2\nmass_kg: 3\n",
       {"a.yaml:4: mass_kg: found 'mass_kg' a second time (first at line 2)",
        "allowed each key once in a mapping"}},
      {"duplicate-nested",
       "stop:\n  time_s: 1\n  time_s: 2\n",
       {"a.yaml:3: stop.time_s: found 'time_s' a second time (first at line 2)"}},
      {"duplicate-in-list",
       "axles:\n  - { x: 1 }\n  - { x: 2, x: 3 }\n",
       {"a.yaml:3: axles[1].x: found 'x' a second time (first at line 3)"}},
      {"duplicate-section",
       "stop: { time_s: 1 }\ndriver: {}\nstop: { distance_m: 2 }\n",
       {"a.yaml:3: stop: found 'stop' a second time (first at line 1)"}},
      {"second-document",
       "a: 1\n---\nb: 2\n",
       {"a.yaml:2: found a second YAML document (the first starts at line 1)",
        "allowed one document per file"}},
      {"too-big",
       "a: '" + std::string(kMaxYamlBytes, 'x') + "'\n",
       {"a.yaml: found 4194310 bytes of YAML", "at most 4 MiB"}},
  };
  for (const auto& c : cases) {
    Diagnostics diag;
    const YamlFile y = load_yaml_string(c.text, "a.yaml", diag);
    ASSERT_EQ(diag.items().size(), 1u) << c.name << "\n" << diag.to_string();
    const std::string line = diag.items()[0].to_string();
    for (const auto& e : c.expect)
      EXPECT_NE(line.find(e), std::string::npos) << c.name << ": no '" << e << "' in\n" << line;
  }
}

TEST(InputLimits, YamlWithinTheLimitsIsRead) {
  Diagnostics diag;
  // 64 levels, 199 000 nodes, anchors and aliases, a "---" that starts the only document.
  std::string deep = repeat("[", 63) + "1" + repeat("]", 63);  // in a mapping: 64 deep
  const YamlFile y = load_yaml_string(
      "---\nd: " + deep + "\nl: [" + repeat("1, ", 99000) + "1]\nx: &x { a: 1 }\ny: *x\n", "a.yaml",
      diag);
  EXPECT_TRUE(diag.empty()) << diag.to_string();
  EXPECT_TRUE(y.root.IsMap());
  EXPECT_EQ(y.root["y"]["a"].as<int>(), 1);
  Diagnostics empty;
  EXPECT_TRUE(load_yaml_string("# only a comment\n", "e.yaml", empty).root.IsNull());
  EXPECT_TRUE(empty.empty());
}

TEST(InputLimits, OnlyRegularFilesAreRead) {
  const fs::path d = scratch("kinds");
  fs::create_directories(d / "folder.yaml");
  ASSERT_EQ(::mkfifo((d / "fifo.yaml").c_str(), 0644), 0);
  std::ofstream(d / "big.yaml") << "a: '" << std::string(kMaxYamlBytes, 'x') << "'\n";
  struct Case {
    fs::path file;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {d / "folder.yaml", "found a folder, not a regular file; allowed a path to a YAML file"},
      {d / "fifo.yaml", "found a fifo (named pipe), not a regular file"},
      {"/dev/zero", "/dev/zero: found a character device, not a regular file"},
      {d / "none.yaml", "found no readable file; allowed a path to an existing YAML file"},
      {d / "big.yaml", "found a file of 4194310 bytes; allowed a YAML file of at most 4 MiB"},
  };
  for (const auto& c : cases) {
    Diagnostics diag;
    load_yaml_file(c.file, diag);
    ASSERT_EQ(diag.items().size(), 1u) << c.file << "\n" << diag.to_string();
    EXPECT_NE(diag.to_string().find(c.expect), std::string::npos) << diag.to_string();
    EXPECT_NE(diag.to_string().find(c.file.string()), std::string::npos) << diag.to_string();
    Diagnostics csv;
    read_csv(c.file, csv);  // the CSV reader refuses the same kinds (no size limit: streamed)
    if (c.file.filename() != "big.yaml") {
      EXPECT_FALSE(csv.empty()) << c.file;
    }
  }
}

TEST(InputLimits, CsvRowsAndLinesAreBounded) {
  const fs::path d = scratch("csv");
  {
    std::ofstream out(d / "rows.csv");
    out << "t_s\n";
    const std::string chunk = repeat("0\n", 1'000'000);
    for (int i = 0; i < 10; ++i) out << chunk;
    out << "0\n";  // row 10^7 + 1
  }
  std::ofstream(d / "long.csv") << "t_s\n1\n" << std::string(kMaxCsvLineBytes + 10, '1') << "\n";
  std::size_t rows = 0;
  Diagnostics diag;
  const bool ok = read_csv_rows(
      d / "rows.csv", diag, [](const std::vector<std::string>&) { return true; },
      [&](const std::vector<double>&, int) { return ++rows, true; });
  EXPECT_FALSE(ok);
  EXPECT_EQ(rows, kMaxCsvRows);
  ASSERT_EQ(diag.items().size(), 1u) << diag.to_string();
  EXPECT_NE(diag.to_string().find("rows.csv:10000002: found more than 10000000 data rows"),
            std::string::npos)
      << diag.to_string();
  Diagnostics lines;
  const CsvTable t = read_csv(d / "long.csv", lines);
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_NE(lines.to_string().find("long.csv:3: found a line of more than 1048576 bytes"),
            std::string::npos)
      << lines.to_string();
}

TEST(InputLimits, InfinityAndHugeNumbersSayFinite) {
  Diagnostics diag;
  const YamlFile y =
      load_yaml_string("a: .inf\nb: 1e306\nc: -.inf\nd: [1, .inf]\n", "n.yaml", diag);
  MapReader m(y.root, y.name, "", diag);
  m.number("a", Range::positive());
  m.number("b", Range::positive());
  m.number("c", Range::closed(0, 1));
  m.numbers("d", Range::positive(), 1, 5);
  const std::string s = diag.to_string();
  EXPECT_NE(s.find("n.yaml:1: a: found .inf; allowed a finite number > 0"), std::string::npos) << s;
  EXPECT_NE(s.find("n.yaml:2: b: found 1e306; allowed a finite number > 0 (at most 1e300"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("n.yaml:3: c: found -.inf; allowed a finite number in [0, 1]"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("n.yaml:4: d[1]: found '.inf'; allowed a finite number > 0"), std::string::npos)
      << s;
}

}  // namespace
}  // namespace iwdsim::io
