// The output folder contract (docs/interface.md, "The output folder"): a run's folder is built
// aside and swapped in whole; SIGINT and SIGTERM leave the previous result as it was and nothing
// beside it (exit 130, 143); folders iwdsim did not write are refused; one run at a time per
// folder; manifest.json, checked by `iwdsim report`.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_fixture.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

// Open loop on a constant road: 2 s, 200 frames, no handling map to measure.
std::string scenario_text(const std::string& rate_hz = "50") {
  return "vehicle: " + std::string(IWDSIM_SOURCE_DIR) +
         "/vehicles/truck-4x4.yaml\n"
         "route: { constant: { length_m: 500 } }\n"
         "driver: { type: open_loop, h: [[0, 0], [0.5, 0.8]] }\n"
         "stop: { time_s: 2 }\n"
         "output: { rate_hz: " +
         rate_hz + " }\n";
}

using test::Files;
using test::files_of;
using test::names_in;

std::string run_args(const fs::path& d, const fs::path& out, const std::string& extra = "") {
  return "run '" + (d / "s.yaml").string() + "' -o '" + out.string() + "' " + extra;
}

nlohmann::json manifest(const fs::path& dir) {
  return nlohmann::json::parse(test::read_text(dir / "manifest.json"));
}

/// A fifo the spawned run waits on at a hook point (IWDSIM_TEST_WAIT_AT).
struct Fifo {
  fs::path path;
  int fd = -1;
  explicit Fifo(fs::path p) : path(std::move(p)) { EXPECT_EQ(mkfifo(path.c_str(), 0600), 0); }
  /// Returns once the run waits at its hook point (it has opened the fifo).
  void wait_for_reader() { fd = ::open(path.c_str(), O_WRONLY); }
  /// Lets the run go on.
  void release() {
    if (fd < 0) return;
    const char c = 'x';
    EXPECT_EQ(::write(fd, &c, 1), 1);
    ::close(fd);
    fd = -1;
  }
  /// After the run was killed: there is no reader to write to.
  void abandon() {
    if (fd >= 0) ::close(fd);
    fd = -1;
  }
  ~Fifo() { release(); }
};

}  // namespace

// At every point of a run, SIGINT and SIGTERM leave the previous result (or the empty folder)
// byte for byte as it was, nothing beside it, and exit 128 + the signal.
TEST(OutputFolder, SignalsLeaveThePreviousResultAndNoDebris) {
  for (const std::string sig : {"INT", "TERM"})
    for (const std::string point : {"simulation", "between-files", "swap"})
      for (const bool previous : {false, true}) {
        const std::string what = sig + " at " + point + (previous ? " over a result" : " empty");
        const fs::path d = test::scratch("outdir-signal");
        test::write_text(d / "s.yaml", scenario_text());
        const fs::path parent = d / "results", out = parent / "out";
        fs::create_directories(out);
        if (previous) {
          ASSERT_EQ(test::iwdsim(run_args(d, out, "--set output.rate_hz=25"), d).status, 0);
        }
        const Files before = files_of(out);
        const auto r =
            test::iwdsim(run_args(d, out), d,
                         "IWDSIM_TEST_SIGNAL_AT=" + point + " IWDSIM_TEST_SIGNAL=" + sig +
                             (point == "simulation" ? " IWDSIM_TEST_SIGNAL_COUNT=10" : ""));
        EXPECT_EQ(r.status, sig == "INT" ? 130 : 143) << what << "\n" << r.err;
        EXPECT_NE(r.err.find("interrupted by SIG" + sig), std::string::npos) << what << r.err;
        EXPECT_EQ(names_in(parent), std::set<std::string>{"out"}) << what;
        EXPECT_TRUE(files_of(out) == before) << what;
        EXPECT_EQ(previous, fs::exists(out / "manifest.json")) << what;
      }
}

// `iwdsim route` writes files, each under a private temporary name: interrupted, the previous
// file stays and no temporary is left.
TEST(OutputFolder, InterruptedRouteLeavesThePreviousFileAndNoDebris) {
  for (const std::string sig : {"INT", "TERM"}) {
    const fs::path d = test::scratch("outdir-route-signal");
    const fs::path csv = d / "r" / "route.csv";
    fs::create_directories(csv.parent_path());
    const std::string args =
        "route --road soil-compacted --length-m 3000 -o '" + csv.string() + "'";
    ASSERT_EQ(test::iwdsim(args + " --seed 2", d).status, 0);
    const std::string before = test::read_text(csv);
    const auto r = test::iwdsim(args + " --seed 3", d,
                                "IWDSIM_TEST_SIGNAL_AT=simulation IWDSIM_TEST_SIGNAL=" + sig);
    EXPECT_EQ(r.status, sig == "INT" ? 130 : 143) << r.err;
    EXPECT_EQ(names_in(csv.parent_path()), std::set<std::string>{"route.csv"});
    EXPECT_TRUE(test::read_text(csv) == before);
  }
}

// A folder iwdsim did not write, or an iwdsim result with a file of the user's in it, is refused
// with exit 2 and one line naming it and why; nothing in it or beside it changes.
TEST(OutputFolder, RefusesFoldersItDidNotWrite) {
  const fs::path d = test::scratch("outdir-refuse");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path home = d / "home";
  test::write_text(home / "thesis.tex", "my thesis\n");
  auto r = test::iwdsim(run_args(d, home), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(home.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("thesis.tex"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hint:"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(test::read_text(home / "thesis.tex"), "my thesis\n");
  EXPECT_EQ(names_in(home), std::set<std::string>{"thesis.tex"});
  // The scenario's own folder (the `-o .` of a user in it).
  r = test::iwdsim(run_args(d, d), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(fs::exists(d / "s.yaml"));
  // A result the user put a file into.
  const fs::path out = d / "res" / "out";
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  test::write_text(out / "notes.txt", "good run\n");
  r = test::iwdsim(run_args(d, out), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(out / "notes.txt"), "good run\n");
  EXPECT_EQ(names_in(d / "res"), std::set<std::string>{"out"});
  // A file where the folder should be.
  test::write_text(d / "file", "x");
  r = test::iwdsim(run_args(d, d / "file"), d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::read_text(d / "file"), "x");
}

// A fifo in place of a result's manifest.json is refused unopened, naming it, with exit 2 (it
// blocked the run until SIGKILL); the fifo stays. A run still waiting after 60 s is killed, so
// that a regression fails the test instead of hanging it.
TEST(OutputFolder, AFifoAsTheManifestIsRefusedAtOnce) {
  const fs::path d = test::scratch("outdir-manifest-fifo");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path out = d / "out";
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  const fs::path manifest_file = out / "manifest.json";
  fs::remove(manifest_file);
  ASSERT_EQ(::mkfifo(manifest_file.c_str(), 0644), 0);
  const pid_t pid = test::spawn_iwdsim(run_args(d, out), d);
  int status = -3;  // still running
  for (int i = 0; i < 600 && status == -3; ++i) {
    int rc = 0;
    if (::waitpid(pid, &rc, WNOHANG) == pid)
      status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    else
      ::usleep(100000);
  }
  if (status == -3) {
    ::kill(pid, SIGKILL);
    (void)test::wait_iwdsim(pid);
  }
  ASSERT_EQ(status, 2) << "-3: the run still waited on the fifo after 60 s and was killed";
  const std::string err = test::read_text(d / "stderr.txt");
  EXPECT_NE(err.find("error: " + manifest_file.string() +
                     ": found a fifo (named pipe), not a regular file"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("hint: name a new folder with -o"), std::string::npos) << err;
  struct stat st {};
  ASSERT_EQ(::lstat(manifest_file.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

// A second run into a folder in use is refused (exit 2); the first completes as if alone.
TEST(OutputFolder, SecondRunIntoAFolderInUseIsRefused) {
  const fs::path d = test::scratch("outdir-concurrent");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path out = d / "res" / "out";
  fs::create_directories(d / "a");
  Fifo fifo(d / "hold");
  const pid_t first = test::spawn_iwdsim(
      run_args(d, out), d / "a",
      "IWDSIM_TEST_WAIT_AT=simulation IWDSIM_TEST_WAIT_FIFO='" + fifo.path.string() + "'");
  fifo.wait_for_reader();  // the first run holds the folder, mid-run
  const auto second = test::iwdsim(run_args(d, out), d);
  EXPECT_EQ(second.status, 2) << second.err;
  EXPECT_NE(second.err.find("in use by another iwdsim"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(out.string()), std::string::npos) << second.err;
  fifo.release();
  EXPECT_EQ(test::wait_iwdsim(first), 0) << test::read_text(d / "a" / "stderr.txt");
  EXPECT_EQ(names_in(d / "res"), std::set<std::string>{"out"});
  EXPECT_EQ(test::iwdsim("report '" + out.string() + "'", d).status, 0);
  // The folder is free again.
  EXPECT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
}

// A run killed by SIGKILL (no handler runs) leaves its temporary folder and lock file; the next
// run removes them.
TEST(OutputFolder, KilledRunsDebrisIsRemovedByTheNextRun) {
  const fs::path d = test::scratch("outdir-killed");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path out = d / "res" / "out";
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  const Files before = files_of(out);
  fs::create_directories(d / "a");
  pid_t pid = 0;
  {
    Fifo fifo(d / "hold");
    pid = test::spawn_iwdsim(
        run_args(d, out, "--set output.rate_hz=10"), d / "a",
        "IWDSIM_TEST_WAIT_AT=swap IWDSIM_TEST_WAIT_FIFO='" + fifo.path.string() + "'");
    fifo.wait_for_reader();  // every file written, just before the swap
    ::kill(pid, SIGKILL);
    EXPECT_EQ(test::wait_iwdsim(pid), -1);
    fifo.abandon();
  }
  EXPECT_TRUE(fs::exists(d / "res" / (".out.iwdsim-tmp-" + std::to_string(pid))));
  EXPECT_TRUE(files_of(out) == before);
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  EXPECT_EQ(names_in(d / "res"), std::set<std::string>{"out"});
}

// A rerun replaces the whole folder: with output.rate_hz 0 no timeseries.csv of the first run is
// left beside the new summary, and the report of it is of the new run.
TEST(OutputFolder, RerunLeavesNoFileOfTheEarlierRun) {
  const fs::path d = test::scratch("outdir-rerun");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path out = d / "out";
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  EXPECT_TRUE(fs::exists(out / "timeseries.csv"));
  EXPECT_TRUE(manifest(out)["files"].contains("timeseries.csv"));
  ASSERT_EQ(test::iwdsim(run_args(d, out, "--set output.rate_hz=0"), d).status, 0);
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  const auto m = manifest(out);
  EXPECT_FALSE(m["files"].contains("timeseries.csv"));
  std::set<std::string> listed = {"manifest.json"};
  for (const auto& [name, entry] : m["files"].items()) listed.insert(name);
  EXPECT_EQ(names_in(out), listed);
  EXPECT_EQ(names_in(out), (std::set<std::string>{"manifest.json", "report.html", "route.csv",
                                                  "requirements.csv", "summary.json"}));
}

// `iwdsim report DIR` refuses a file the manifest does not list and a file whose hash differs.
TEST(OutputFolder, ReportChecksTheManifest) {
  const fs::path d = test::scratch("outdir-report");
  test::write_text(d / "s.yaml", scenario_text());
  const fs::path out = d / "out", other = d / "other";
  ASSERT_EQ(test::iwdsim(run_args(d, out, "--set output.rate_hz=0"), d).status, 0);
  ASSERT_EQ(test::iwdsim(run_args(d, other), d).status, 0);
  const std::string report = "report '" + out.string() + "'";
  EXPECT_EQ(test::iwdsim(report, d).status, 0);
  // The timeseries of another run put beside this one.
  fs::copy_file(other / "timeseries.csv", out / "timeseries.csv");
  auto r = test::iwdsim(report, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("timeseries.csv: found a file that manifest.json does not list"),
            std::string::npos)
      << r.err;
  fs::remove(out / "timeseries.csv");
  // A route.csv changed after the run.
  const std::string route = test::read_text(out / "route.csv");
  test::write_text(out / "route.csv", route + "9999,0,0,0.8,0.015,0,0,0,0\n");
  r = test::iwdsim(report, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("route.csv: found SHA-256"), std::string::npos) << r.err;
  test::write_text(out / "route.csv", route);
  // report.html is rebuilt and its manifest entry with it.
  r = test::iwdsim(report, d);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::iwdsim(report, d).status, 0);
  // No manifest: not a result of this iwdsim.
  fs::remove(out / "manifest.json");
  r = test::iwdsim(report, d);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("manifest.json: found no such file"), std::string::npos) << r.err;
}

// Identical runs into two folders: the same run id and the same files with the same hashes
// (summary.json and report.html hold the run's wall-clock time, solver.wall_s: they are compared
// without it).
TEST(OutputFolder, IdenticalRunsGiveIdenticalManifests) {
  const fs::path d = test::scratch("outdir-identical");
  test::write_text(d / "s.yaml", scenario_text());
  ASSERT_EQ(test::iwdsim(run_args(d, d / "a"), d).status, 0);
  ASSERT_EQ(test::iwdsim(run_args(d, d / "b"), d).status, 0);
  ASSERT_EQ(test::iwdsim(run_args(d, d / "c", "--set stop.time_s=1.5"), d).status, 0);
  const auto a = manifest(d / "a"), b = manifest(d / "b"), c = manifest(d / "c");
  EXPECT_EQ(a["format"], "iwdsim-result");
  EXPECT_EQ(a["command"], "run");
  EXPECT_EQ(a["run_id"].get<std::string>().size(), 64u);
  EXPECT_EQ(a["run_id"], b["run_id"]);
  EXPECT_NE(a["run_id"], c["run_id"]);  // another scenario
  for (const char* f : {"timeseries.csv", "route.csv", "requirements.csv"}) {
    EXPECT_EQ(a["files"][f], b["files"][f]) << f;
    EXPECT_EQ(a["files"][f]["size_bytes"].get<std::uintmax_t>(), fs::file_size(d / "a" / f));
  }
  std::set<std::string> na, nb;
  for (const auto& [n, e] : a["files"].items()) na.insert(n);
  for (const auto& [n, e] : b["files"].items()) nb.insert(n);
  EXPECT_EQ(na, nb);
  auto untimed = [&](const fs::path& dir) {
    auto j = nlohmann::json::parse(test::read_text(dir / "summary.json"));
    j["solver"].erase("wall_s");
    j["solver"].erase("realtime_factor");
    return j;
  };
  EXPECT_EQ(untimed(d / "a"), untimed(d / "b"));
}

// A folder of an iwdsim from before manifests (only iwdsim's file names, summary.json among them)
// is still replaced, whole.
TEST(OutputFolder, ReplacesAResultFromBeforeManifests) {
  const fs::path d = test::scratch("outdir-legacy");
  test::write_text(d / "s.yaml", scenario_text("0"));
  const fs::path out = d / "out";
  test::write_text(out / "summary.json", "{}\n");
  test::write_text(out / "timeseries.csv", "t_s\n0\n");
  test::write_text(out / "timeseries.csv.tmp", "t_s\n");
  ASSERT_EQ(test::iwdsim(run_args(d, out), d).status, 0);
  EXPECT_FALSE(fs::exists(out / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "timeseries.csv.tmp"));
  EXPECT_TRUE(fs::exists(out / "manifest.json"));
}
