// The JSON reader of the formats kit (io/json_file.hpp): regular files only, never blocking, a
// size and depth limit, parse errors as FILE:LINE:COLUMN, and checked access whose refusals
// name the file and the key path, never the library's text.
#include "io/json_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>

#include "io/diagnostics.hpp"

namespace iwdsim::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / ("json-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& f, const std::string& text) {
  std::ofstream(f, std::ios::binary | std::ios::trunc) << text;
}

/// The one error line `body` throws as InputError ("" when it throws none).
template <class F>
std::string refusal(F&& body) {
  try {
    body();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().items().size(), 1u) << e.what();
    return e.what();
  }
  return "";
}

JsonDocument parsed(const std::string& text) {
  return parse_json_text(text, {"state.json", "a state file of iwdsim", "start again"});
}

TEST(TextPosition, CountsLinesAndCharactersFromOne) {
  const std::string t = "ab\ncd\n\xc3\xa9x";  // é is two bytes, one character
  EXPECT_EQ(text_position(t, 0).line, 1);
  EXPECT_EQ(text_position(t, 0).column, 1);
  EXPECT_EQ(text_position(t, 4).line, 2);
  EXPECT_EQ(text_position(t, 4).column, 2);
  EXPECT_EQ(text_position(t, 8).line, 3);  // the x after é
  EXPECT_EQ(text_position(t, 8).column, 2);
  EXPECT_EQ(text_position(t, 100).column, 3);  // past the end: after the last character
}

TEST(JsonFile, MalformedJsonIsToldByLineAndColumn) {
  struct Case {
    std::string text, expect;
  };
  for (const Case& c : {
           Case{"{\n  \"a\": 1,\n  \"b\": nope\n}\n",
                "error: state.json:3:9: found malformed JSON at 'o'"},
           Case{"{\"a\": [1, 2,]}", "state.json:1:13: found malformed JSON at ']'"},
           Case{"{\"a\": 1", "state.json:1:8: found malformed JSON (it ends too early)"},
           Case{"", "state.json:1:1: found malformed JSON (it ends too early)"},
           Case{"{\"a\": \"\xff\"}", "state.json:1:8: found malformed JSON at the byte 0xff"},
           Case{"{\"a\":\n [1, 1e400]}",
                "state.json:2:6: found a number beyond the range of a double (1e400)"},
           Case{std::string(65, '[') + std::string(65, ']'),
                "state.json:1:65: found JSON nested more than 64 deep"},
       }) {
    const std::string e = refusal([&] { (void)parsed(c.text); });
    EXPECT_NE(e.find(c.expect), std::string::npos) << e;
    EXPECT_NE(e.find("allowed a state file of iwdsim; hint: start again"), std::string::npos) << e;
    EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
    EXPECT_EQ(e.find("syntax error"), std::string::npos) << e;
  }
  EXPECT_NO_THROW((void)parsed(std::string(64, '[') + std::string(64, ']')));
  // Brackets inside strings do not nest.
  EXPECT_NO_THROW((void)parsed("{\"a\": \"" + std::string(100, '[') + "\\\"\"}"));
}

TEST(JsonFile, TypedGettersReadWhatIsThere) {
  const JsonDocument doc = parsed(
      R"({"plan": "p.yaml", "jobs": 12, "x": 2.5, "whole": 3.0, "ok": true, "none": null,
          "shard": [1, 4], "figures": [1, null, 2], "d": {"b": 1, "a": {"c": "z"}}})");
  const JsonValue r = doc.root();
  EXPECT_EQ(r.member("plan").string(), "p.yaml");
  EXPECT_EQ(r.member("jobs").size(100), 12u);
  EXPECT_EQ(r.member("jobs").integer(-5, 12), 12);
  EXPECT_EQ(r.member("whole").integer(0, 3), 3);
  EXPECT_DOUBLE_EQ(r.member("x").number(), 2.5);
  EXPECT_DOUBLE_EQ(r.member("jobs").number(), 12.0);
  EXPECT_TRUE(r.member("ok").boolean());
  EXPECT_TRUE(std::isnan(r.member("none").number_or_null()));
  EXPECT_DOUBLE_EQ(r.member("x").number_or_null(), 2.5);
  const auto shard = r.member("shard").array(2, 2);
  EXPECT_EQ(shard[1].size(10), 4u);
  EXPECT_EQ(shard[1].key_path(), "shard[1]");
  const auto f = r.member("figures").numbers(true);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_TRUE(std::isnan(f[1]));
  EXPECT_EQ(f[2], 2.0);
  const auto d = r.member("d").object();
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].first, "a");
  EXPECT_EQ(d[0].second.member("c").key_path(), "d.a.c");
  EXPECT_TRUE(r.has("plan"));
  EXPECT_FALSE(r.has("nothing"));
  EXPECT_FALSE(r.optional_member("nothing").has_value());
  EXPECT_EQ(r.optional_member("jobs")->size(12), 12u);
}

TEST(JsonFile, MissingKeysAndWrongTypesNameTheFileAndKeyPath) {
  const JsonDocument doc = parsed(
      R"({"plan": 7, "jobs": -1, "big": 18446744073709551615, "x": 2.5, "none": null,
          "shard": [1], "figures": [1, "a"], "d": {"a": {"c": "z"}}, "t": "long text"})");
  const JsonValue r = doc.root();
  struct Case {
    std::function<void()> body;
    std::string expect;
  };
  const std::string tail = " (a state file of iwdsim); hint: start again";
  for (const Case& c : std::initializer_list<Case>{
           {[&] { (void)r.member("format"); },
            "error: state.json: format: found no value (missing key); allowed a state file of "
            "iwdsim; hint: start again"},
           {[&] { (void)r.member("d").member("a").member("q"); },
            "state.json: d.a.q: found no value (missing key)"},
           {[&] { (void)r.member("plan").string(); },
            "state.json: plan: found a number (7); allowed text" + tail},
           {[&] { (void)r.member("t").number(); },
            "t: found text ('long text'); allowed a number" + tail},
           {[&] { (void)r.member("none").number(); }, "none: found null; allowed a number"},
           {[&] { (void)r.member("jobs").size(100); },
            "jobs: found a number (-1); allowed an integer in [0, 100]"},
           {[&] { (void)r.member("big").integer(0, 10); },
            "big: found a number (18446744073709551615); allowed an integer in [0, 10]"},
           {[&] { (void)r.member("x").integer(0, 10); },
            "x: found a number (2.5); allowed an integer in [0, 10]"},
           {[&] { (void)r.member("x").boolean(); },
            "x: found a number (2.5); allowed true or false"},
           {[&] { (void)r.member("shard").array(2, 2); },
            "shard: found a list of 1 item; allowed a list of 2 items"},
           {[&] { (void)r.member("figures").numbers(true); },
            "figures[1]: found text ('a'); allowed a number or null"},
           {[&] { (void)r.member("d").array(); }, "d: found an object; allowed a list"},
           {[&] { (void)r.member("shard").object(); },
            "shard: found a list of 1 item; allowed an object"},
           {[&] { (void)r.member("plan").member("a"); },
            "plan: found a number (7); allowed an object"},
           {[&] { r.member("t").refuse("'long text'", "a plan file"); },
            "t: found 'long text'; allowed a plan file" + tail},
       }) {
    const std::string e = refusal(c.body);
    EXPECT_NE(e.find(c.expect), std::string::npos) << e;
  }
  const std::string e = refusal([] { (void)parsed("[1, 2]").root(); });
  EXPECT_NE(e.find("state.json: found a list of 2 items; allowed a state file of iwdsim (a JSON "
                   "object)"),
            std::string::npos)
      << e;
  EXPECT_EQ(parsed("[1, 2]").any_root().array().size(), 2u);
}

TEST(JsonFile, ValuesOutliveTheirDocument) {
  std::optional<JsonValue> v;
  {
    const JsonDocument doc = parsed(R"({"a": {"b": [1, 2, 3]}})");
    v = doc.root().member("a").member("b");
  }
  EXPECT_EQ(v->numbers().size(), 3u);
  EXPECT_EQ(v->key_path(), "a.b");
}

TEST(JsonFile, OnlyRegularFilesOfBoundedSizeAreRead) {
  const fs::path d = scratch("files");
  write(d / "ok.json", "{\"a\": 1}\n");
  EXPECT_EQ(read_json_file(d / "ok.json", "a state file").root().member("a").size(1), 1u);
  ASSERT_EQ(::mkfifo((d / "fifo.json").c_str(), 0644), 0);
  fs::create_directory(d / "dir.json");
  fs::create_symlink(d / "fifo.json", d / "link.json");
  write(d / "big.json", "[" + std::string(2000, ' ') + "]");
  struct Case {
    fs::path file;
    std::string expect;
  };
  for (const Case& c : {
           Case{d / "fifo.json", "found a fifo (named pipe), not a regular file"},
           Case{d / "link.json", "found a fifo (named pipe), not a regular file"},
           Case{d / "dir.json", "found a folder, not a regular file"},
           Case{d / "none.json", "found no readable file"},
           Case{d / "big.json",
                "found a file of 2002 bytes; allowed a state file of at most 1000 bytes"},
           Case{"/dev/zero", "found a character device, not a regular file"},
       }) {
    const std::string e =
        refusal([&] { (void)read_json_file(c.file, "a state file", "start again", 1000); });
    EXPECT_NE(e.find(c.file.string() + ": " + c.expect), std::string::npos) << e;
    EXPECT_NE(e.find("hint: start again"), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace iwdsim::io
