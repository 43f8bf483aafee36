// io::ResultDir (docs/interface.md, "The output folder"): built aside, swapped in whole, locked,
// with a manifest; io::temp_beside and the SHA-256 of the manifest.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/json_file.hpp"
#include "io/result_dir.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const auto d = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.insert(e.path().filename());
  return n;
}

}  // namespace

TEST(ResultDir, Sha256IsOpenSslsOfTheBytes) {
  EXPECT_EQ(io::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const fs::path d = scratch("resultdir-sha");
  io::write_file_atomic(d / "f", "abc");
  EXPECT_EQ(io::sha256_file(d / "f"), io::sha256_hex("abc"));
}

TEST(ResultDir, BuildsAsideAndSwapsInWhole) {
  const fs::path d = scratch("resultdir-swap");
  const fs::path out = d / "out";
  {
    io::ResultDir r(out);
    EXPECT_EQ(r.path().parent_path(), d);
    EXPECT_EQ(r.path().filename(), ".out.iwdsim-tmp-" + std::to_string(getpid()));
    io::write_file_atomic(r.path() / "a.csv", "1\n");
    io::write_file_atomic(r.path() / "b.csv", "2\n");
    EXPECT_FALSE(fs::exists(out));
    r.commit("id1", "run");
  }
  EXPECT_EQ(names_in(d), std::set<std::string>{"out"});
  EXPECT_EQ(names_in(out), (std::set<std::string>{"a.csv", "b.csv", "manifest.json"}));
  const auto m = nlohmann::json::parse(read(out / "manifest.json"));
  EXPECT_EQ(m["run_id"], "id1");
  EXPECT_EQ(m["files"]["a.csv"]["sha256"], io::sha256_hex("1\n"));
  EXPECT_EQ(m["files"]["a.csv"]["size_bytes"], 2);
  // A second result replaces the first whole: b.csv is gone.
  {
    io::ResultDir r(out);
    io::write_file_atomic(r.path() / "a.csv", "3\n");
    r.commit("id2", "run");
  }
  EXPECT_EQ(names_in(d), std::set<std::string>{"out"});
  EXPECT_EQ(names_in(out), (std::set<std::string>{"a.csv", "manifest.json"}));
  EXPECT_EQ(read(out / "a.csv"), "3\n");
  // Not committed (an exception, a signal): the result stays, nothing is left beside it.
  {
    io::ResultDir r(out);
    io::write_file_atomic(r.path() / "a.csv", "4\n");
  }
  EXPECT_EQ(names_in(d), std::set<std::string>{"out"});
  EXPECT_EQ(read(out / "a.csv"), "3\n");
  EXPECT_NO_THROW(io::verify_manifest(out, ""));
}

TEST(ResultDir, RefusesFoldersItDidNotWriteAndFoldersInUse) {
  const fs::path d = scratch("resultdir-refuse");
  fs::create_directories(d / "user");
  io::write_file_atomic(d / "user" / "x.txt", "mine");
  EXPECT_THROW(io::ResultDir r(d / "user"), io::InputError);
  EXPECT_EQ(names_in(d), std::set<std::string>{"user"});
  EXPECT_EQ(read(d / "user" / "x.txt"), "mine");
  fs::create_directories(d / "empty");
  {
    io::ResultDir a(d / "empty");
    // flock(2) locks conflict between two open files, even in one process.
    EXPECT_THROW(io::ResultDir b(d / "empty"), io::InputError);
    EXPECT_THROW(io::ResultDir c(d / "empty/"), io::InputError);  // the same folder
    a.commit("id", "run");
  }
  EXPECT_NO_THROW(io::ResultDir again(d / "empty"));
  EXPECT_EQ(names_in(d), (std::set<std::string>{"empty", "user"}));
}

TEST(ResultDir, RemovesTheTemporaryFoldersOfKilledRuns) {
  const fs::path d = scratch("resultdir-stale");
  fs::create_directories(d / ".out.iwdsim-tmp-999999999" / "x");
  fs::create_directories(d / ".out.iwdsim-old-999999998");
  fs::create_directories(d / ".other.iwdsim-tmp-999999999");  // another folder's
  {
    io::ResultDir r(d / "out");
    r.commit("id", "run");
  }
  EXPECT_EQ(names_in(d), (std::set<std::string>{".other.iwdsim-tmp-999999999", "out"}));
}

TEST(ResultDir, AtomicFilesUseAPrivateTemporaryNameAndStaleOnesAreRemoved) {
  const fs::path d = scratch("resultdir-atomic");
  {
    io::AtomicFile f(d / "r.csv");
    f.stream() << "x";
    EXPECT_EQ(names_in(d), std::set<std::string>{".r.csv.iwdsim-tmp-" + std::to_string(getpid())});
  }
  EXPECT_TRUE(names_in(d).empty());
  io::write_file_atomic(d / ".r.csv.iwdsim-tmp-999999999", "stale");
  io::write_file_atomic(d / (".r.csv.iwdsim-tmp-" + std::to_string(getpid())), "ours");
  io::remove_stale_temps(d / "r.csv");
  EXPECT_EQ(names_in(d), std::set<std::string>{".r.csv.iwdsim-tmp-" + std::to_string(getpid())});
}

// What a run checks of a folder's manifest.json before it replaces the folder: every key read
// with checked access, so that a manifest of other types is "not iwdsim's", never a library
// exception (a "format" that is not text made nlohmann's value() throw type_error: exit 1).
TEST(ResultDir, AManifestOfOtherTypesIsNotIwdsims) {
  const std::vector<std::string> names = {"manifest.json", "summary.json"};
  const auto refusal = [&](const std::string& text) {
    return io::manifest_refusal(io::parse_json_text(text, {"m.json", "a manifest.json", ""}),
                                names);
  };
  const std::string not_ours = "a manifest.json that is not iwdsim's";
  for (const char* text :
       {R"([])", R"(1)", R"(null)", R"({})", R"({"format": 1, "files": {}})",
        R"({"format": null, "files": {}})", R"({"format": ["iwdsim-result"]})",
        R"({"format": "iwdsim-result"})", R"({"format": "iwdsim-result", "files": []})",
        R"({"format": "other", "files": {"summary.json": {}}})"})
    EXPECT_EQ(refusal(text), not_ours) << text;
  EXPECT_EQ(refusal(R"({"format": "iwdsim-result", "files": {"summary.json": 1}})"), "");
  EXPECT_EQ(refusal(R"({"format": "iwdsim-result", "files": {}})"),
            "an iwdsim result that also holds 'summary.json', which iwdsim did not write");
}

// A fifo, a folder or a dangling link in place of manifest.json is refused by read_manifest
// without being opened, naming the file; an absent or damaged one is nullopt.
TEST(ResultDir, ReadManifestRefusesWhatIsNotARegularFileUnopened) {
  const fs::path d = scratch("resultdir-manifest-kinds");
  const auto message_of = [](const fs::path& dir) {
    try {
      (void)io::read_manifest(dir, "hint: h");
    } catch (const io::InputError& e) {
      return e.diagnostics().to_string();
    }
    return std::string("not refused");
  };
  fs::create_directories(d / "fifo");
  ASSERT_EQ(::mkfifo((d / "fifo" / "manifest.json").c_str(), 0644), 0);
  EXPECT_NE(message_of(d / "fifo")
                .find((d / "fifo" / "manifest.json").string() +
                      ": found a fifo (named pipe), not a regular file"),
            std::string::npos)
      << message_of(d / "fifo");
  EXPECT_NE(message_of(d / "fifo").find("hint: h"), std::string::npos);
  fs::create_directories(d / "folder" / "manifest.json");
  EXPECT_NE(message_of(d / "folder").find("found a folder, not a regular file"), std::string::npos)
      << message_of(d / "folder");
  fs::create_directories(d / "dangling");
  fs::create_symlink("nowhere.json", d / "dangling" / "manifest.json");
  EXPECT_NE(message_of(d / "dangling").find("dangling/manifest.json"), std::string::npos)
      << message_of(d / "dangling");
  fs::create_directories(d / "absent");
  EXPECT_FALSE(io::read_manifest(d / "absent", ""));
  fs::create_directories(d / "broken");
  io::write_file_atomic(d / "broken" / "manifest.json", "{\"format\": ");
  EXPECT_FALSE(io::read_manifest(d / "broken", ""));
  // A run refuses such a folder, naming the file; the fifo stays.
  EXPECT_THROW(io::ResultDir r(d / "fifo"), io::InputError);
  struct stat st {};
  ASSERT_EQ(::lstat((d / "fifo" / "manifest.json").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}
