// `iwdsim campaign` under damage and faults (docs/campaigns.md §3, docs/interface.md "campaign"):
// every file it reads back damaged, missing a key, of the wrong type, truncated, a folder, a
// fifo or a link is refused with exit status 2 naming the file and key, and changes nothing;
// SIGTERM and SIGKILL at each checkpoint, a full disk and a damaged record leave the earlier
// result intact, and the resume gives the bytes of an uninterrupted run.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "../cli/cli_fixture.hpp"
#include "campaign/plan.hpp"
#include "io/diagnostics.hpp"

namespace iwdsim::campaign {
namespace {

namespace fs = std::filesystem;
using test::iwdsim;
using test::read_text;
using test::scratch;
using test::write_text;

/// Four short jobs: two gear ratios × two seeds on 30 m of the paper's soil road.
std::string tiny_plan() {
  return std::string("scenario: ") + IWDSIM_SOURCE_DIR +
         "/scenarios/paper-8x8-soil.yaml\n"
         "seeds: 1..2\n"
         "set: { stop.distance_m: 30, route.length_m: 30 }\n"
         "design:\n"
         "  grid:\n"
         "    vehicle.gear.ratio: [8, 12]\n";
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

/// iwdsim ARGS, ended after 60 s (a command that hangs on a fifo fails, not the test run).
test::CliResult bounded(const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd " + q(dir) + " && exec timeout -k 2 60 '" + IWDSIM_EXE + "' " + args +
                          " > " + q(dir / "stdout.txt") + " 2> " + q(dir / "stderr.txt");
  const int rc = std::system(cmd.c_str());
  test::CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(dir / "stdout.txt");
  r.err = read_text(dir / "stderr.txt");
  return r;
}

std::string campaign_args(const fs::path& d, const std::string& out = "out") {
  return "campaign " + q(d / "plan.yaml") + " -o " + q(d / out) + " -j 1";
}

/// Every file under `root` (path -> type and bytes), to see that a refusal changed nothing.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::end(it); ++it) {
    const auto st = fs::symlink_status(it->path());
    std::string v = std::to_string(static_cast<int>(st.type()));
    if (st.type() == fs::file_type::regular) v += read_text(it->path());
    s[fs::relative(it->path(), root).string()] = v;
  }
  return s;
}

/// The bytes of an uninterrupted -j 1 run of tiny_plan(), once per test process.
const std::map<std::string, std::string>& reference() {
  static const std::map<std::string, std::string> files = [] {
    const fs::path d = scratch(std::string("faults-reference-") +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(d / "plan.yaml", tiny_plan());
    const auto r = iwdsim(campaign_args(d), d);
    EXPECT_EQ(r.status, 0) << r.err;
    std::map<std::string, std::string> f;
    for (const char* n : {"campaign.csv", "campaign.json"}) f[n] = read_text(d / "out" / n);
    return f;
  }();
  return files;
}

void expect_reference_bytes(const fs::path& out) {
  for (const auto& [name, bytes] : reference()) {
    ASSERT_TRUE(fs::exists(out / name)) << out / name;
    EXPECT_EQ(read_text(out / name), bytes) << name << " of " << out;
  }
}

/// A finished campaign folder of tiny_plan() in `d`/out.
void finished(const fs::path& d) {
  write_text(d / "plan.yaml", tiny_plan());
  const auto r = iwdsim(campaign_args(d), d);
  ASSERT_EQ(r.status, 0) << r.err;
}

struct Damage {
  std::string name;
  std::function<void(const fs::path&)> apply;  // on the file
  std::string expect;                          // in stderr
};

/// Each key of the state: missing, and of a wrong type.
std::vector<Damage> state_damages() {
  std::vector<Damage> v;
  const std::map<std::string, nlohmann::json> wrong = {
      {"format", 7},     {"format_version", "1"}, {"plan", nlohmann::json::array()},
      {"plan_hash", 12}, {"build_id", nullptr},   {"jobs", -4},
      {"shard", "1/3"}};
  for (const auto& [key, bad] : wrong) {
    v.push_back({"no " + key,
                 [key = key](const fs::path& f) {
                   auto j = nlohmann::json::parse(read_text(f));
                   j.erase(key);
                   write_text(f, j.dump(2));
                 },
                 "campaign-state.json: " + key + ": found no value (missing key)"});
    v.push_back({key + " of the wrong type",
                 [key = key, bad = bad](const fs::path& f) {
                   auto j = nlohmann::json::parse(read_text(f));
                   j[key] = bad;
                   write_text(f, j.dump(2));
                 },
                 "campaign-state.json: " + key + ": found "});
  }
  v.push_back(
      {"shard of one element",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j["shard"] = {1};
         write_text(f, j.dump(2));
       },
       "campaign-state.json: shard: found a list of 1 item; allowed null, or a list [I, N]"});
  v.push_back(
      {"shard 0 of 3",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j["shard"] = {0, 3};
         write_text(f, j.dump(2));
       },
       "campaign-state.json: shard[0]: found a number (0); allowed a shard number from 1 to N"});
  v.push_back({"truncated",
               [](const fs::path& f) {
                 const std::string t = read_text(f);
                 write_text(f, t.substr(0, t.size() / 2));
               },
               "campaign-state.json:"});
  v.push_back({"empty", [](const fs::path& f) { write_text(f, ""); },
               "campaign-state.json:1:1: found malformed JSON (it ends too early)"});
  v.push_back({"a list", [](const fs::path& f) { write_text(f, "[1, 2]\n"); },
               "campaign-state.json: found a list of 2 items; allowed a campaign-state.json"});
  v.push_back({"a folder",
               [](const fs::path& f) {
                 fs::remove(f);
                 fs::create_directory(f);
               },
               "campaign-state.json: found a folder, not a regular file"});
  v.push_back({"a fifo",
               [](const fs::path& f) {
                 fs::remove(f);
                 ASSERT_EQ(::mkfifo(f.c_str(), 0644), 0);
               },
               "campaign-state.json: found a fifo (named pipe), not a regular file"});
  v.push_back({"a symbolic link to a copy",
               [](const fs::path& f) {
                 fs::copy_file(f, f.string() + ".copy");
                 fs::remove(f);
                 fs::create_symlink(f.filename().string() + ".copy", f);
               },
               "campaign-state.json: found a symbolic link, not a regular file"});
  return v;
}

TEST(CampaignFaults, EveryDamageOfTheStateFileIsRefusedNamingFileAndKey) {
  const fs::path base = scratch("faults-state");
  finished(base);
  for (const Damage& dmg : state_damages()) {
    SCOPED_TRACE(dmg.name);
    const fs::path d = scratch("faults-state-case");
    fs::copy(base, d, fs::copy_options::recursive);
    dmg.apply(d / "out" / "campaign-state.json");
    const auto before = snapshot(d / "out");
    // Resume and merge both read the state; neither may crash, hang or change anything.
    const auto r = bounded(campaign_args(d), d);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(dmg.expect), std::string::npos) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    const auto m = bounded("campaign merge " + q(d / "out") + " -o " + q(d / "merged"), d);
    EXPECT_EQ(m.status, 2) << m.err;
    EXPECT_NE(m.err.find(dmg.expect), std::string::npos) << m.err;
    EXPECT_FALSE(fs::exists(d / "merged"));
    EXPECT_TRUE(before == snapshot(d / "out")) << "a refusal changed the folder";
  }
}

/// A record's damages: the resume refuses it naming the file (and key), the earlier result
/// stays; with the record removed, the resume runs that job again and gives the same bytes.
TEST(CampaignFaults, DamagedRecordIsRefusedThenRunAgainWhenRemoved) {
  const std::vector<Damage> damages = {
      {"truncated",
       [](const fs::path& f) {
         const std::string t = read_text(f);
         write_text(f, t.substr(0, 40));
       },
       "rows/0000001.json:1:41: found malformed JSON (it ends too early); allowed a job record "
       "written by iwdsim campaign; hint: remove it to run the job again"},
      {"no figures",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j.erase("figures");
         write_text(f, j.dump());
       },
       "rows/0000001.json: figures: found no value (missing key)"},
      {"a figure of text",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j["figures"][2] = "fast";
         write_text(f, j.dump());
       },
       "rows/0000001.json: figures[2]: found text ('fast'); allowed a number or null"},
      {"the histogram one cell short",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j["histogram"]["seconds"].erase(0);
         write_text(f, j.dump());
       },
       "rows/0000001.json: histogram.seconds: found a list of"},
      {"another job's",
       [](const fs::path& f) {
         auto j = nlohmann::json::parse(read_text(f));
         j["job"] = 3;
         write_text(f, j.dump());
       },
       "rows/0000001.json: found job: 3 (the record of another job"},
      {"a fifo",
       [](const fs::path& f) {
         fs::remove(f);
         ASSERT_EQ(::mkfifo(f.c_str(), 0644), 0);
       },
       "rows/0000001.json: found a fifo (named pipe), not a job record"},
      {"a folder",
       [](const fs::path& f) {
         fs::remove(f);
         fs::create_directory(f);
       },
       "rows/0000001.json: found a folder, not a job record"},
      {"a symbolic link",
       [](const fs::path& f) {
         fs::rename(f, f.string() + ".moved");
         fs::create_symlink(f.filename().string() + ".moved", f);
       },
       "rows/0000001.json: found a symbolic link, not a job record"},
  };
  const fs::path base = scratch("faults-record");
  finished(base);
  for (const Damage& dmg : damages) {
    SCOPED_TRACE(dmg.name);
    const fs::path d = scratch("faults-record-case");
    fs::copy(base, d, fs::copy_options::recursive);
    const fs::path rec = d / "out" / "rows" / "0000001.json";
    dmg.apply(rec);
    const std::string csv = read_text(d / "out" / "campaign.csv");
    const auto r = bounded(campaign_args(d), d);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(dmg.expect), std::string::npos) << r.err;
    EXPECT_EQ(read_text(d / "out" / "campaign.csv"), csv) << "the earlier result changed";
    fs::remove_all(rec);
    fs::remove(rec.string() + ".moved");
    const auto again = iwdsim(campaign_args(d), d);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_NE(again.err.find("(3 done before)"), std::string::npos) << again.err;
    expect_reference_bytes(d / "out");
  }
}

/// rows/ that is not a folder, stale temporaries of killed writers (removed on resume, a user's
/// file of a similar name kept).
TEST(CampaignFaults, RowsFolderAndStaleTemporaries) {
  const fs::path d = scratch("faults-rows");
  finished(d);
  const fs::path rows = d / "out" / "rows";
  // Temporaries of a killed writer (pid 999999999 is no process): removed on resume.
  write_text(rows / ".0000002.json.iwdsim-tmp-999999999", "{\"job\": 2, \"fig");
  write_text(d / "out" / ".campaign.csv.iwdsim-tmp-999999998", "job,point");
  write_text(rows / "notes.txt", "mine");
  const auto r = iwdsim(campaign_args(d), d);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(rows / ".0000002.json.iwdsim-tmp-999999999"));
  EXPECT_FALSE(fs::exists(d / "out" / ".campaign.csv.iwdsim-tmp-999999998"));
  EXPECT_EQ(read_text(rows / "notes.txt"), "mine");
  expect_reference_bytes(d / "out");
  // rows/ a file: refused, nothing removed.
  fs::rename(rows, d / "rows-moved");
  write_text(rows, "not a folder");
  const auto f = iwdsim(campaign_args(d), d);
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_NE(f.err.find("rows: found a regular file, not a folder"), std::string::npos) << f.err;
}

/// SIGTERM and SIGKILL at each checkpoint of a campaign: planning, after a job's record, with
/// every output written aside (before the renames); then resumed, the bytes of an
/// uninterrupted run. A completed folder interrupted while rewriting keeps its files.
TEST(CampaignFaults, SignalsAtEveryCheckpointThenResumeGivesTheSameBytes) {
  for (const char* point : {"plan", "job", "outputs"}) {
    for (const char* how : {"TERM", "KILL"}) {
      SCOPED_TRACE(std::string(point) + " " + how);
      const fs::path d = scratch("faults-signal");
      write_text(d / "plan.yaml", tiny_plan());
      if (std::string(how) == "TERM") {
        const auto t =
            iwdsim(campaign_args(d), d,
                   fmt::format("IWDSIM_TEST_SIGNAL_AT={} IWDSIM_TEST_SIGNAL=TERM", point));
        EXPECT_EQ(t.status, 143) << t.err;
      } else {
        const fs::path fifo = d / "wait.fifo";
        ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
        const std::string bg = test::iwdsim_command(
            campaign_args(d), d,
            fmt::format("IWDSIM_TEST_WAIT_AT={} IWDSIM_TEST_WAIT_FIFO={}", point, q(fifo)));
        write_text(d / "kill.sh", "(" + bg + ") & pid=$!\nexec 3> " + q(fifo) +
                                      "\nkill -KILL $pid\nwait $pid\nexit 0\n");
        ASSERT_EQ(std::system(("timeout 120 bash " + q(d / "kill.sh")).c_str()), 0);
      }
      EXPECT_FALSE(fs::exists(d / "out" / "campaign.csv")) << "results of an interrupted run";
      if (std::string(point) == "plan") {
        EXPECT_FALSE(fs::exists(d / "out"));
      }
      const auto r = iwdsim(campaign_args(d), d);
      ASSERT_EQ(r.status, 0) << r.err;
      expect_reference_bytes(d / "out");
    }
  }
  // A completed folder, rerun and stopped with its outputs written aside: the earlier files.
  const fs::path d = scratch("faults-signal-rerun");
  finished(d);
  const auto t =
      iwdsim(campaign_args(d), d, "IWDSIM_TEST_SIGNAL_AT=outputs IWDSIM_TEST_SIGNAL=TERM");
  EXPECT_EQ(t.status, 143) << t.err;
  expect_reference_bytes(d / "out");
  for (const auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().filename().string().find(".iwdsim-tmp-"), std::string::npos) << e.path();
}

/// A small tmpfs: the campaign fills it and stops (exit 1, an I/O failure, named); every
/// record left is whole; with room again, the resume gives the bytes of an uninterrupted run.
TEST(CampaignFaults, FullDiskThenResumeGivesTheSameBytes) {
  const fs::path d = scratch("faults-disk");
  write_text(d / "plan.yaml", tiny_plan());
  const fs::path disk = d / "disk";
  fs::create_directories(disk);
  // Room for the state and about one record (each ~12.5 kB, written aside and renamed).
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=24k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno)
                 << "): needs root and a mount namespace that allows it";
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{disk};
  const auto full = iwdsim(campaign_args(d, "disk/out"), d);
  EXPECT_EQ(full.status, 1) << full.err;
  EXPECT_NE(full.err.find("error: "), std::string::npos) << full.err;
  EXPECT_FALSE(fs::exists(disk / "out" / "campaign.csv"));
  for (const auto& e : fs::directory_iterator(disk / "out" / "rows")) {
    EXPECT_EQ(e.path().filename().string().find(".iwdsim-tmp-"), std::string::npos)
        << "a temporary left: " << e.path();
    EXPECT_TRUE(nlohmann::json::accept(read_text(e.path()))) << "a partial record " << e.path();
  }
  ASSERT_EQ(::mount("tmpfs", disk.c_str(), "tmpfs", MS_REMOUNT, "size=4m"), 0)
      << std::strerror(errno);
  const auto r = iwdsim(campaign_args(d, "disk/out"), d);
  ASSERT_EQ(r.status, 0) << r.err;
  expect_reference_bytes(disk / "out");
  // A read-only file system: refused at once, exit 2, with the folder named.
  ASSERT_EQ(::mount("tmpfs", disk.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=4m"), 0);
  const auto ro = iwdsim(campaign_args(d, "disk/other"), d);
  EXPECT_EQ(ro.status, 2) << ro.err;
  EXPECT_NE(ro.err.find("disk/other"), std::string::npos) << ro.err;
  EXPECT_EQ(ro.err.find("filesystem error"), std::string::npos) << ro.err;
}

/// merge writes into an empty folder or the same plan's merge folder, never another plan's.
TEST(CampaignFaults, MergeOnlyIntoAnEmptyFolderOrTheSamePlansMerge) {
  const fs::path d = scratch("faults-merge");
  write_text(d / "plan.yaml", tiny_plan());
  std::string dirs;
  for (int i = 1; i <= 2; ++i) {
    const fs::path s = d / ("s" + std::to_string(i));
    const auto r = iwdsim(
        "campaign " + q(d / "plan.yaml") + " -o " + q(s) + fmt::format(" --shard {}/2 -j 1", i), d);
    ASSERT_EQ(r.status, 0) << r.err;
    dirs += " " + q(s);
  }
  ASSERT_EQ(iwdsim("campaign merge" + dirs + " -o " + q(d / "merged"), d).status, 0);
  expect_reference_bytes(d / "merged");
  // Again into the same plan's merge: allowed, the same bytes.
  const auto again = iwdsim("campaign merge" + dirs + " -o " + q(d / "merged"), d);
  ASSERT_EQ(again.status, 0) << again.err;
  expect_reference_bytes(d / "merged");
  // Another plan's merge folder, and a whole campaign's folder: refused, untouched.
  const fs::path other = d / "other";
  write_text(other / "plan.yaml", tiny_plan() + "    vehicle.cooling.flow_lpm: [30]\n");
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(
        iwdsim("campaign " + q(other / "plan.yaml") + " -o " +
                   q(other / ("s" + std::to_string(i))) + fmt::format(" --shard {}/2 -j 1", i),
               other)
            .status,
        0);
  ASSERT_EQ(iwdsim("campaign merge " + q(other / "s1") + " " + q(other / "s2") + " -o " +
                       q(other / "merged"),
                   other)
                .status,
            0);
  const auto before = snapshot(other / "merged");
  const auto into = iwdsim("campaign merge" + dirs + " -o " + q(other / "merged"), d);
  EXPECT_EQ(into.status, 2) << into.err;
  EXPECT_NE(into.err.find("the merge of another plan"), std::string::npos) << into.err;
  EXPECT_TRUE(before == snapshot(other / "merged"));
  finished(d / "whole");
  const auto whole_before = snapshot(d / "whole" / "out");
  const auto w = iwdsim("campaign merge" + dirs + " -o " + q(d / "whole" / "out"), d);
  EXPECT_EQ(w.status, 2) << w.err;
  EXPECT_NE(w.err.find("did not write (it holds 'campaign-state.json'"), std::string::npos)
      << w.err;
  EXPECT_TRUE(whole_before == snapshot(d / "whole" / "out"));
}

std::string plan_error(const std::string& text) {
  const fs::path d = scratch("faults-plan");
  write_text(d / "plan.yaml", text);
  try {
    load_plan(d / "plan.yaml");
  } catch (const io::InputError& e) {
    return e.diagnostics().to_string();
  }
  return "accepted";
}

/// A plan whose design or set: gives a key the campaign sets in every job itself is refused at
/// the plan's line: campaign.csv labels only what ran.
TEST(CampaignFaults, KeysTheCampaignSetsItselfAreRefusedAtThePlansLine) {
  const std::string head =
      std::string("scenario: ") + IWDSIM_SOURCE_DIR + "/scenarios/paper-8x8-soil.yaml\n";
  EXPECT_NE(plan_error(head + "seeds: 1\nroads: [gravel, soil-compacted]\ndesign:\n  grid:\n"
                              "    route.road: [gravel, soil-compacted]\n")
                .find("plan.yaml:6: design.grid.route.road: found a key the campaign sets itself "
                      "(every job's route.road is its road from roads:)"),
            std::string::npos);
  EXPECT_NE(plan_error(head + "seeds: 1..2\ndesign:\n  grid:\n    route.seed: [1, 2]\n")
                .find("plan.yaml:5: design.grid.route.seed: found a key the campaign sets itself"),
            std::string::npos);
  EXPECT_NE(plan_error(head + "seeds: 1\ndesign:\n  grid:\n    output.rate_hz: [10, 20]\n")
                .find("plan.yaml:5: design.grid.output.rate_hz: found a key the campaign sets "
                      "itself (every job runs with output.rate_hz 0"),
            std::string::npos);
  EXPECT_NE(plan_error(head + "seeds: 1\ndesign:\n  latin_hypercube:\n    points: 2\n    keys:\n"
                              "      route.seed: [1, 5]\n")
                .find("plan.yaml:7: design.latin_hypercube.keys.route.seed: found a key the "
                      "campaign sets itself"),
            std::string::npos);
  EXPECT_NE(plan_error(head + "seeds: 1\nset: { route.seed: 4 }\n")
                .find("plan.yaml:3: set.route.seed: found '4', a key the campaign sets itself"),
            std::string::npos);
  // Without roads:, a grid over route.road is what runs, labelled in its own column.
  EXPECT_EQ(plan_error(head + "seeds: 1\nset: { stop.distance_m: 10 }\ndesign:\n  grid:\n"
                              "    route.road: [gravel, soil-compacted]\n"),
            "accepted");
}

/// 64 keys of 2 values are 2^64 design points: refused, not wrapped round to a plan of 0 jobs;
/// the cap is checked before any point is made.
TEST(CampaignFaults, GridCountsDoNotOverflow) {
  std::string text = std::string("scenario: ") + IWDSIM_SOURCE_DIR +
                     "/scenarios/paper-8x8-soil.yaml\nseeds: 1\n"
                     "design:\n  grid:\n";
  for (int k = 0; k < 64; ++k) text += fmt::format("    vehicle.k{}: [1, 2]\n", k);
  EXPECT_NE(plan_error(text).find("plan.yaml:5: design.grid: found 1.845e+19 design points"),
            std::string::npos)
      << plan_error(text);
  // check says so too, exit 2.
  const fs::path d = scratch("faults-overflow");
  write_text(d / "plan.yaml", text);
  const auto c = iwdsim("check " + q(d / "plan.yaml"), d);
  EXPECT_EQ(c.status, 2) << c.out;
  const auto r = iwdsim("campaign " + q(d / "plan.yaml") + " -o " + q(d / "out"), d);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(d / "out"));
  // 1000 × 1000 points of 2 seeds: 2·10^6 jobs, refused before the points are made.
  std::string big = std::string("scenario: ") + IWDSIM_SOURCE_DIR +
                    "/scenarios/paper-8x8-soil.yaml\nseeds: 1..2\ndesign:\n  grid:\n"
                    "    vehicle.gear.ratio: [";
  for (int i = 0; i < 1000; ++i) big += (i ? ", " : "") + std::to_string(5 + i * 0.01);
  big += "]\n    vehicle.cooling.flow_lpm: [";
  for (int i = 0; i < 1000; ++i) big += (i ? ", " : "") + std::to_string(10 + i);
  big += "]\n";
  EXPECT_NE(plan_error(big).find("found 1000000 design points × 2 routes = 2e+06 jobs"),
            std::string::npos)
      << plan_error(big);
}

/// A grid's check loads one scenario per distinct value of independent keys, every
/// combination of related ones.
TEST(CampaignFaults, GridCheckCostsPerDistinctValueOfIndependentKeys) {
  // Two keys of different mappings: 1000 + 1000 - 1 scenarios for 10^6 points.
  const CheckCases ind =
      grid_check_cases({"vehicle.gear.ratio", "vehicle.cooling.flow_lpm"}, {1000, 1000}, 0);
  EXPECT_EQ(ind.cases.size(), 1999u);
  EXPECT_EQ(ind.groups.size(), 2u);
  // Keys of one mapping (the motor's corner speed relates them): every combination.
  const CheckCases rel = grid_check_cases(
      {"vehicle.motor.max_torque_nm", "vehicle.motor.max_power_kw", "driver.qualification"},
      {3, 4, 2}, 0);
  EXPECT_EQ(rel.cases.size(), 3u * 4u + 1u);
  // A section's own key with its mappings' keys; the solver's frame with the stop time.
  EXPECT_EQ(grid_check_cases({"vehicle.mass_kg", "vehicle.gear.ratio"}, {5, 5}, 0).cases.size(),
            25u);
  EXPECT_EQ(grid_check_cases({"solver.frame_s", "stop.time_s"}, {3, 3}, 0).cases.size(), 9u);
  // Route keys with every road.
  EXPECT_EQ(grid_check_cases({"route.length_m", "vehicle.gear.ratio"}, {4, 3}, 2).cases.size(),
            4u * 2u + 2u);
  // A point's index: first key slowest, as load_plan enumerates them.
  const CheckCases two = grid_check_cases({"a.x.y", "b.x.y"}, {2, 3}, 0);
  std::set<std::size_t> points;
  for (const auto& c : two.cases) points.insert(c.first);
  EXPECT_EQ(points, (std::set<std::size_t>{0, 1, 2, 3}));
}

/// --keep-runs under MPI is refused with a clear message, before anything is written.
TEST(CampaignFaults, KeepRunsUnderMpiIsRefused) {
#ifndef IWDSIM_MPI
  GTEST_SKIP() << "built with IWDSIM_MPI=OFF";
#endif
  ASSERT_EQ(std::system("command -v mpirun > /dev/null"), 0) << "mpirun not found (openmpi-bin)";
  const fs::path d = scratch("faults-mpi-keep");
  write_text(d / "plan.yaml", tiny_plan());
  const std::string cmd =
      "cd " + q(d) +
      " && OMPI_MCA_btl_vader_single_copy_mechanism=none "
      "OMPI_MCA_mca_base_component_disable_dlclose=1 "
      "ASAN_OPTIONS=\"${ASAN_OPTIONS}:fast_unwind_on_malloc=0\" timeout 120 mpirun "
      "--allow-run-as-root --oversubscribe -n 2 '" +
      std::string(IWDSIM_EXE) +
      "' campaign plan.yaml -o out --keep-runs > stdout.txt 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, 2) << read_text(d / "stderr.txt");
  EXPECT_NE(read_text(d / "stderr.txt")
                .find("error: command line: --keep-runs: found --keep-runs under MPI (2 ranks)"),
            std::string::npos)
      << read_text(d / "stderr.txt");
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
}  // namespace iwdsim::campaign
