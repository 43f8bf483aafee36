// The bad-input corpus (docs/interface.md, "Errors"): every case of tests/cli/bad_input/cases.yaml
// is one ctest test. A case writes files into a scratch folder that holds a copy of the repo's
// vehicles/, roads/, scenarios/, inputs/ and of tests/cli/bad_input/files/ (as corpus/), runs
// `iwdsim check` and `iwdsim run` (or the one command it names) there and asserts, for each:
// the exit status; the substrings stderr must hold (file, line, key path, what is allowed);
// the error-line format; and, for a refusal, that nothing in the scratch folder changed (the -o
// folder was not created, a previous result and user files are byte for byte as they were, no
// temporary left); for an accepted case, that every JSON and CSV file it wrote holds only finite
// numbers. check and run must agree: the same status and, when check is given the
// scenario run is given, the same error lines. tests/cli/bad_input/README.md describes the table.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "io/result_dir.hpp"

using namespace iwdsim;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = IWDSIM_SOURCE_DIR;
const fs::path kTable = kSource / "tests" / "cli" / "bad_input" / "cases.yaml";

const std::set<std::string> kClasses = {"limits",     "backward", "replay",  "located",
                                        "duplicates", "seed",     "set",     "range",
                                        "output",     "nonsense", "messages"};
const std::set<std::string> kKinds = {
    "vehicle",   "road", "scenario",    "route_csv",       "replay_csv", "trace_csv", "loss_map",
    "input_map", "cli",  "sizing_plan", "motor_datasheet", "opendrive",  "gps_track"};

// One file (or folder, fifo, link) a case writes into its scratch folder, in table order.
struct FileSpec {
  std::string path;  // relative to the scratch folder
  std::string from;  // start from this file of the scratch folder ("" : path itself, if any)
  std::string text;  // whole content (instead of from)
  bool has_text = false;
  std::vector<std::pair<std::string, std::string>> replace;  // first occurrence of each
  std::string append;
  std::string repeat;  // appended `times` times (huge files)
  long times = 0;
  bool dir = false, fifo = false;
  std::string symlink;  // a symbolic link to this target
  int mode = -1;        // chmod after writing (octal in the table)
  bool rehash = false;  // a file of a result folder: its manifest entry is made to match it
};

struct Case {
  std::string name, klass, kind, note;
  std::vector<FileSpec> files;
  std::string run;  // arguments of `iwdsim run` before `-o OUT`; "" : no run
  std::string out = "out";
  std::string check;    // the file of `iwdsim check`; "" : no check
  std::string command;  // instead of run: another command line (route, report, drive)
  std::string env;      // VAR=value ... for every command
  int status = 2;
  std::vector<std::string> expect, expect_run, expect_check;
  bool same_errors = true;  // check's stderr equals run's (when check is given run's scenario)
  bool previous = false;    // OUT holds a valid earlier result before the commands
  std::string stop_reason;  // status 0: summary.json's stop_reason
  bool parser = false;      // the message is the command-line parser's, not an error line
  bool window = false;      // needs a build with IWDSIM_WINDOW (iwdsim drive)
  bool not_root = false;    // permissions do not hold for root
  std::string skip;         // a known bug: the case is skipped with this reason
};

std::string scalar(const YAML::Node& n) {
  return n.IsDefined() && !n.IsNull() ? n.as<std::string>() : std::string();
}

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> v;
  if (!n.IsDefined() || n.IsNull()) return v;
  if (n.IsScalar()) return {n.as<std::string>()};
  for (const auto& x : n) v.push_back(x.as<std::string>());
  return v;
}

void known_keys(const YAML::Node& n, const std::set<std::string>& keys, const std::string& where) {
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!keys.count(k)) throw std::runtime_error(where + ": unknown key '" + k + "'");
  }
}

FileSpec read_file_spec(const YAML::Node& n, const std::string& where) {
  known_keys(n,
             {"path", "from", "text", "replace", "append", "repeat", "times", "dir", "fifo",
              "symlink", "mode", "rehash"},
             where);
  FileSpec f;
  f.path = scalar(n["path"]);
  if (f.path.empty()) throw std::runtime_error(where + ": a file without path");
  f.from = scalar(n["from"]);
  f.has_text = n["text"].IsDefined();
  f.text = scalar(n["text"]);
  for (const auto& r : n["replace"]) {
    if (!r.IsSequence() || r.size() != 2)
      throw std::runtime_error(where + ": replace items are [old, new]");
    f.replace.emplace_back(r[0].as<std::string>(), r[1].IsNull() ? "" : r[1].as<std::string>());
  }
  f.append = scalar(n["append"]);
  f.repeat = scalar(n["repeat"]);
  f.times = n["times"].IsDefined() ? n["times"].as<long>() : 0;
  f.dir = n["dir"].IsDefined() && n["dir"].as<bool>();
  f.fifo = n["fifo"].IsDefined() && n["fifo"].as<bool>();
  f.symlink = scalar(n["symlink"]);
  f.rehash = n["rehash"].IsDefined() && n["rehash"].as<bool>();
  if (n["mode"].IsDefined()) f.mode = std::stoi(n["mode"].as<std::string>(), nullptr, 8);
  return f;
}

Case read_case(const YAML::Node& n, const YAML::Node& defaults) {
  const std::string name = scalar(n["name"]);
  const std::string where =
      kTable.filename().string() + ":" + std::to_string(n.Mark().line + 1) + " (" + name + ")";
  known_keys(n, {"name",       "class",        "kind",        "note",     "files",       "run",
                 "out",        "check",        "command",     "env",      "status",      "expect",
                 "expect_run", "expect_check", "same_errors", "previous", "stop_reason", "parser",
                 "window",     "not_root",     "skip"},
             where);
  Case c;
  c.name = name;
  if (c.name.empty() ||
      c.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw std::runtime_error(where + ": a name is [a-z0-9_]+");
  c.klass = scalar(n["class"]);
  c.kind = scalar(n["kind"]);
  if (!kClasses.count(c.klass)) throw std::runtime_error(where + ": unknown class " + c.klass);
  if (!kKinds.count(c.kind)) throw std::runtime_error(where + ": unknown kind " + c.kind);
  c.note = scalar(n["note"]);
  for (const auto& f : n["files"]) c.files.push_back(read_file_spec(f, where));
  c.command = scalar(n["command"]);
  if (c.command.empty()) {
    c.run = n["run"].IsDefined() ? scalar(n["run"]) : scalar(defaults["run"]);
    // check: the scenario run is given, unless the case names another file or none (~).
    c.check = n["check"].IsDefined() ? scalar(n["check"]) : c.run.substr(0, c.run.find(' '));
    c.same_errors = c.check == c.run.substr(0, c.run.find(' '));
  } else if (n["run"].IsDefined()) {
    throw std::runtime_error(where + ": command replaces run");
  } else {
    c.check = scalar(n["check"]);  // none unless named: check of the scenario the command reads
  }
  if (n["out"].IsDefined()) c.out = scalar(n["out"]);
  c.env = scalar(n["env"]);
  if (n["status"].IsDefined()) c.status = n["status"].as<int>();
  c.expect = strings(n["expect"]);
  c.expect_run = strings(n["expect_run"]);
  c.expect_check = strings(n["expect_check"]);
  if (n["same_errors"].IsDefined()) c.same_errors = n["same_errors"].as<bool>();
  c.previous = n["previous"].IsDefined() && n["previous"].as<bool>();
  c.stop_reason = scalar(n["stop_reason"]);
  c.parser = n["parser"].IsDefined() && n["parser"].as<bool>();
  c.window =
      (n["window"].IsDefined() && n["window"].as<bool>()) || c.command.rfind("drive", 0) == 0;
  c.not_root = n["not_root"].IsDefined() && n["not_root"].as<bool>();
  c.skip = scalar(n["skip"]);
  if (c.status == 2 && c.expect.empty() && c.expect_run.empty() && c.expect_check.empty())
    throw std::runtime_error(where + ": a refusal says what stderr must name (expect)");
  if (c.status == 0 && c.stop_reason.empty() && !c.run.empty())
    throw std::runtime_error(where + ": a run that must end says how (stop_reason)");
  return c;
}

// The table, or the reason it cannot be read (then one case fails with it).
struct Table {
  std::vector<Case> cases;
  std::string error;
};

const Table& table() {
  static const Table kRead = [] {
    Table t;
    try {
      const YAML::Node root = YAML::LoadFile(kTable.string());
      known_keys(root, {"defaults", "cases"}, kTable.string());
      std::set<std::string> names;
      for (const auto& n : root["cases"]) {
        t.cases.push_back(read_case(n, root["defaults"]));
        if (!names.insert(t.cases.back().name).second)
          throw std::runtime_error("case " + t.cases.back().name + " twice");
      }
    } catch (const std::exception& e) {
      t.error = e.what();
      t.cases.clear();
    }
    return t;
  }();
  return kRead;
}

std::vector<Case> cases_or_placeholder() {
  if (!table().cases.empty()) return table().cases;
  Case c;
  c.name = "table_is_readable";
  return {c};
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string substitute(std::string s, const fs::path& work) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"{work}", work.string()}, {"{src}", kSource.string()}})
    for (std::size_t p; (p = s.find(from)) != std::string::npos;) s.replace(p, from.size(), to);
  return s;
}

struct Outcome {
  std::string command;
  int status = -1;
  std::string out, err;
};

// Runs `iwdsim ARGS` (shell text) in `work`, roads found there, bounded in time.
Outcome iwdsim_in(const std::string& args, const fs::path& work, const fs::path& logs,
                  const std::string& env) {
  const fs::path out = logs / "stdout.txt", err = logs / "stderr.txt";
  const std::string cmd = "cd " + shell_quote(work.string()) +
                          " && exec env IWDSIM_DATA_DIR=" + shell_quote(work.string()) + " " + env +
                          " timeout -k 5 100 " + shell_quote(IWDSIM_EXE) + " " + args + " > " +
                          shell_quote(out.string()) + " 2> " + shell_quote(err.string());
  const int rc = std::system(cmd.c_str());
  Outcome o;
  o.command = "iwdsim " + args;
  o.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  o.out = test::read_text(out);
  o.err = test::read_text(err);
  return o;
}

// Everything under `root`: relative path -> kind, permissions and bytes.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> s;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::path p = it->path();
    const auto st = fs::symlink_status(p);
    std::string v = std::to_string(static_cast<int>(st.type())) + " " +
                    std::to_string(static_cast<unsigned>(st.permissions())) + " ";
    if (st.type() == fs::file_type::regular) v += test::read_text(p);
    if (st.type() == fs::file_type::symlink) v += fs::read_symlink(p).string();
    s[fs::relative(p, root).string()] = v;
  }
  return s;
}

// What differs between two snapshots, one line per path.
std::string changes(const std::map<std::string, std::string>& before,
                    const std::map<std::string, std::string>& after) {
  std::string d;
  for (const auto& [p, v] : before) {
    const auto it = after.find(p);
    if (it == after.end())
      d += "  removed " + p + "\n";
    else if (it->second != v)
      d += "  changed " + p + "\n";
  }
  for (const auto& [p, v] : after)
    if (!before.count(p)) d += "  created " + p + "\n";
  return d;
}

void copy_tree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// A valid earlier result (the paper's scenario, 5 m), made once for all cases and processes:
// under a lock, keyed by the executable, so a rebuilt iwdsim makes a new one.
fs::path previous_result() {
  const fs::path base = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "corpus-previous";
  fs::create_directories(base);
  struct stat st {};
  ::stat(IWDSIM_EXE, &st);
  const std::string key = std::to_string(st.st_mtim.tv_sec) + "." +
                          std::to_string(st.st_mtim.tv_nsec) + "-" + std::to_string(st.st_size);
  const fs::path result = base / key / "out";
  const int fd = ::open((base / "lock").c_str(), O_CREAT | O_RDWR, 0644);
  EXPECT_GE(fd, 0);
  ::flock(fd, LOCK_EX);
  if (!fs::exists(result / "manifest.json")) {
    for (const auto& e : fs::directory_iterator(base))
      if (e.is_directory()) fs::remove_all(e.path());
    const fs::path build = base / (key + ".tmp");
    fs::create_directories(build);
    const auto r = test::iwdsim("run scenarios/paper-8x8-soil.yaml --set stop.distance_m=5 -o " +
                                    shell_quote((build / "out").string()),
                                build);
    EXPECT_EQ(r.status, 0) << r.err;
    fs::create_directories(base / key);
    fs::rename(build / "out", result);
    fs::remove_all(build);
  }
  ::flock(fd, LOCK_UN);
  ::close(fd);
  return result;
}

void write_files(const Case& c, const fs::path& work) {
  for (const FileSpec& f : c.files) {
    const fs::path p = work / substitute(f.path, work);
    SCOPED_TRACE(f.path);
    fs::create_directories(p.parent_path());
    if (f.fifo || !f.symlink.empty()) fs::remove(p);  // in place of a copied file
    if (f.dir) {
      fs::create_directories(p);
    } else if (f.fifo) {
      ASSERT_EQ(::mkfifo(p.c_str(), 0644), 0) << p;
    } else if (!f.symlink.empty()) {
      fs::create_symlink(substitute(f.symlink, work), p);
    } else {
      std::string text;
      if (f.has_text) {
        text = substitute(f.text, work);
      } else {
        const fs::path from = f.from.empty() ? p : work / f.from;
        ASSERT_TRUE(fs::is_regular_file(from)) << "no file " << from << " to start from";
        text = test::read_text(from);
      }
      for (const auto& [old_text, new_text] : f.replace) {
        const auto at = text.find(old_text);
        ASSERT_NE(at, std::string::npos) << "'" << old_text << "' is not in " << f.path;
        text.replace(at, old_text.size(), substitute(new_text, work));
      }
      text += substitute(f.append, work);
      if (f.times > 0) {
        text.reserve(text.size() + f.repeat.size() * static_cast<std::size_t>(f.times));
        for (long i = 0; i < f.times; ++i) text += f.repeat;
      }
      test::write_text(p, text);
    }
    if (f.rehash) {  // the manifest's entry made to match, so that only the content is wrong
      const fs::path m = p.parent_path() / "manifest.json";
      auto j = nlohmann::json::parse(test::read_text(m));
      const std::string bytes = test::read_text(p);
      j["files"][p.filename().string()] = {{"sha256", io::sha256_hex(bytes)},
                                           {"size_bytes", bytes.size()}};
      test::write_text(m, j.dump(2) + "\n");
    }
    if (f.mode >= 0) fs::permissions(p, static_cast<fs::perms>(f.mode));
  }
}

// Gives every folder and file back to its owner, so that the next run can remove it.
void unlock_tree(const fs::path& root) {
  std::error_code ec;
  fs::permissions(root, fs::perms::owner_all, fs::perm_options::add, ec);
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (!it->is_symlink()) fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add);
}

// Each line of a refusal is an error line (or an indented hint that follows one).
std::string not_error_lines(const std::string& err) {
  std::istringstream in(err);
  std::string line, bad;
  while (std::getline(in, line))
    if (!line.empty() && line.rfind("error: ", 0) != 0 && line[0] != ' ') bad += line + "\n";
  return bad;
}

// Every output number is finite (docs/interface.md "Outputs of `iwdsim run`"). JSON: no null but
// where a key is "not applicable" by its definition (kNullable, key paths with list indices as
// []); a non-finite number cannot be in JSON (nlohmann writes it as null), and a file that does
// not parse fails. CSV: no cell that reads as a non-finite number (inf, nan, their spellings) or
// says null, and no empty cell but the `peak` rows' t_end_s of requirements.csv (a peak has no
// window that ends); text cells (labels) pass. Returns one line per problem, at most 10 per file.
const std::set<std::string> kNullable = {
    // no settled distance: the running average left its band in the last bucket (docs/report.md)
    "running_average.settled_distance_m",
    // no radiator suffices at this coolant flow (docs/report.md §1, cooling need)
    "coolant.required_eps_cmin_wpk",
    "requirements.radiator_eps_cmin_wpk",
};

void null_paths(const nlohmann::json& j, const std::string& path, std::vector<std::string>& out) {
  if (j.is_null()) {
    if (!kNullable.count(path)) out.push_back(path + ": null");
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) null_paths(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array()) {
    for (const auto& v : j) null_paths(v, path + "[]", out);
  } else if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    out.push_back(path + ": " + j.dump());
  }
}

// A CSV cell that stands for a number that is not one: empty, null, or inf/nan as strtod reads it.
bool bad_cell(const std::string& cell) {
  if (cell.empty()) return true;
  std::string lower;
  for (char ch : cell) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower == "null" || lower == "none") return true;
  char* end = nullptr;
  const double x = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && !std::isfinite(x);
}

std::vector<std::string> non_finite_numbers(const fs::path& file) {
  std::vector<std::string> out;
  const std::string text = test::read_text(file);
  if (file.extension() == ".json") {
    try {
      null_paths(nlohmann::json::parse(text), "", out);
    } catch (const std::exception& e) {
      out.push_back(std::string("does not parse: ") + e.what());
    }
  } else if (file.extension() == ".csv") {
    std::istringstream in(text);
    std::string line, header;
    std::getline(in, header);
    std::vector<std::string> names;
    std::stringstream hs(header);
    for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
    const bool requirements = file.filename() == "requirements.csv";
    for (int ln = 2; std::getline(in, line) && out.size() < 10; ++ln) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
      if (!line.empty() && line.back() == ',') cells.emplace_back();
      auto column = [&](const char* n) {
        const auto it = std::find(names.begin(), names.end(), n);
        return it == names.end() ? std::string::npos : static_cast<std::size_t>(it - names.begin());
      };
      const std::size_t label = column("window_label"), t_end = column("t_end_s");
      const bool peak = requirements && label < cells.size() && cells[label] == "peak";
      for (std::size_t col = 0; col < cells.size(); ++col) {
        const std::string& cell = cells[col];
        if (peak && col == t_end && cell.empty()) continue;
        if (bad_cell(cell))
          out.push_back("line " + std::to_string(ln) + ", " +
                        (col < names.size() ? names[col] : "column " + std::to_string(col + 1)) +
                        ": '" + cell + "'");
      }
    }
  }
  if (out.size() > 10) out.resize(10);
  return out;
}

// Cases print as their names (gtest_discover_tests shows the parameter beside each test).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, Case) {
  ASSERT_TRUE(table().error.empty()) << kTable << ": " << table().error;
  const Case& c = GetParam();
  if (!c.skip.empty()) GTEST_SKIP() << "known bug: " << c.skip;
#ifndef IWDSIM_WINDOW
  if (c.window) GTEST_SKIP() << "needs iwdsim drive (a build with IWDSIM_WINDOW)";
#endif
  if (c.not_root && ::geteuid() == 0) GTEST_SKIP() << "root is not held by permissions";
  RecordProperty("class", c.klass);
  RecordProperty("kind", c.kind);
  const fs::path root = fs::path(IWDSIM_BINARY_DIR) / "test-scratch" / "corpus" / c.name;
  if (fs::exists(root)) unlock_tree(root);
  fs::remove_all(root);
  const fs::path work = root / "work", logs = root / "logs";
  fs::create_directories(logs);
  for (const char* d : {"vehicles", "roads", "scenarios", "inputs"})
    copy_tree(kSource / d, work / d);
  copy_tree(kSource / "tests" / "cli" / "bad_input" / "files", work / "corpus");
  if (c.previous) copy_tree(previous_result(), work / c.out);
  write_files(c, work);
  if (HasFatalFailure()) return;
  const auto before = snapshot(work);

  struct Step {
    std::string what, args;
    const std::vector<std::string>* extra;
  };
  std::vector<Step> steps;
  if (!c.command.empty()) steps.push_back({"command", substitute(c.command, work), nullptr});
  if (!c.check.empty()) steps.push_back({"check", "check " + c.check, &c.expect_check});
  if (!c.run.empty())
    steps.push_back({"run", "run " + substitute(c.run, work) + " -o " + c.out, &c.expect_run});
  std::map<std::string, Outcome> outcomes;
  for (const Step& s : steps) {
    const Outcome o = iwdsim_in(s.args, work, logs, c.env);
    outcomes[s.what] = o;
    SCOPED_TRACE(o.command);
    EXPECT_EQ(o.status, c.status) << "stderr:\n" << o.err << "stdout:\n" << o.out;
    std::vector<std::string> expect = c.expect;
    if (s.extra) expect.insert(expect.end(), s.extra->begin(), s.extra->end());
    for (const auto& e : expect)
      EXPECT_NE(o.err.find(substitute(e, work)), std::string::npos)
          << "stderr does not name '" << e << "':\n"
          << o.err;
    for (const char* crash : {"AddressSanitizer", "LeakSanitizer", "runtime error:", "terminate"})
      EXPECT_EQ(o.err.find(crash), std::string::npos) << o.err;
    if (c.status != 0) {
      EXPECT_TRUE(o.out.empty()) << "a refusal printed on stdout:\n" << o.out;
      if (!c.parser) {
        EXPECT_EQ(o.err.rfind("error: ", 0), 0u) << o.err;
        EXPECT_EQ(not_error_lines(o.err), "") << "lines that are not error lines, in\n" << o.err;
      }
      const std::string changed = changes(before, snapshot(work));
      EXPECT_EQ(changed, "") << "a refused command changed the scratch folder:\n" << changed;
    }
  }
  const std::string other = outcomes.count("run") ? "run" : "command";
  if (c.status != 0 && outcomes.count("check") && outcomes.count(other) && c.same_errors) {
    EXPECT_EQ(outcomes["check"].err, outcomes[other].err) << "check and " << other << " disagree";
  }
  if (c.status == 0) {
    // Every JSON and CSV file the commands wrote or changed holds only finite numbers.
    const auto after = snapshot(work);
    int checked = 0;
    for (const auto& [rel, v] : after) {
      const auto it = before.find(rel);
      if (it != before.end() && it->second == v) continue;
      const fs::path f = work / rel;
      if (!fs::is_regular_file(f) || (f.extension() != ".json" && f.extension() != ".csv"))
        continue;
      ++checked;
      for (const std::string& p : non_finite_numbers(f))
        ADD_FAILURE() << rel << ": not a finite number: " << p;
    }
    if (!c.run.empty()) {
      EXPECT_GT(checked, 0) << "an accepted run wrote no JSON or CSV file";
    }
  }
  if (c.status == 0 && !c.run.empty() && !c.stop_reason.empty()) {
    const fs::path summary = work / c.out / "summary.json";
    ASSERT_TRUE(fs::exists(summary)) << outcomes["run"].err;
    const auto j = nlohmann::json::parse(test::read_text(summary));
    EXPECT_EQ(j.value("stop_reason", ""), c.stop_reason)
        << "after " << j.value("duration_s", 0.0) << " s, " << j.value("distance_m", 0.0) << " m";
  }
  unlock_tree(root);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Corpus, ::testing::ValuesIn(cases_or_placeholder()), case_name);

// The corpus covers what the issue asks: at least 100 cases, five of each class and of each file
// kind. The counts are printed (and in the test's XML properties).
TEST(CorpusTable, CoversEveryClassAndKind) {
  ASSERT_TRUE(table().error.empty()) << kTable << ": " << table().error;
  std::map<std::string, int> by_class, by_kind;
  for (const auto& k : kClasses) by_class[k] = 0;
  for (const auto& k : kKinds) by_kind[k] = 0;
  for (const Case& c : table().cases) ++by_class[c.klass], ++by_kind[c.kind];
  std::string report = "cases: " + std::to_string(table().cases.size()) + "\nper class:";
  for (const auto& [k, n] : by_class) report += " " + k + " " + std::to_string(n);
  report += "\nper kind:";
  for (const auto& [k, n] : by_kind) report += " " + k + " " + std::to_string(n);
  std::printf("%s\n", report.c_str());
  EXPECT_GE(table().cases.size(), 100u);
  for (const auto& [k, n] : by_class) EXPECT_GE(n, 5) << "class " << k;
  for (const auto& [k, n] : by_kind) EXPECT_GE(n, 5) << "kind " << k;
}

// The corpus's own files are good: each case's failure is its patch's.
TEST(CorpusTable, FixturesAreValid) {
  const fs::path root = test::scratch("corpus-fixtures");
  const fs::path work = root / "work";
  for (const char* d : {"vehicles", "roads", "scenarios", "inputs"})
    copy_tree(kSource / d, work / d);
  copy_tree(kSource / "tests" / "cli" / "bad_input" / "files", work / "corpus");
  for (const auto& e : fs::directory_iterator(work / "corpus")) {
    if (e.path().extension() != ".yaml") continue;
    const auto r = iwdsim_in("check corpus/" + e.path().filename().string(), work, root, "");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.err;
  }
}

}  // namespace
