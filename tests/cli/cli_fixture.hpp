// Runs the iwdsim executable from tests and captures its exit status and output.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace iwdsim::test {

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

/// A fresh scratch directory under the build tree for one test.
inline std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::path(IWDSIM_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The shell command that runs iwdsim from the source tree, `env` (VAR=value ...) set, with its
/// output in `dir`/stdout.txt and stderr.txt.
inline std::string iwdsim_command(const std::string& args, const std::filesystem::path& dir,
                                  const std::string& env = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  return std::string("cd '") + IWDSIM_SOURCE_DIR + "' && " + env + " exec '" + IWDSIM_EXE + "' " +
         args + " > '" + out.string() + "' 2> '" + err.string() + "'";
}

inline CliResult iwdsim(const std::string& args, const std::filesystem::path& dir,
                        const std::string& env = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = iwdsim_command(args, dir, env);
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// Starts iwdsim in the background (its pid is iwdsim's own: the shell execs it).
inline pid_t spawn_iwdsim(const std::string& args, const std::filesystem::path& dir,
                          const std::string& env = "") {
  const std::string cmd = iwdsim_command(args, dir, env);
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Waits for a spawned iwdsim; its exit status, or -1 when a signal ended it.
inline int wait_iwdsim(pid_t pid) {
  int rc = 0;
  if (waitpid(pid, &rc, 0) != pid) return -2;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// The files directly in `dir` by name, with their bytes (none when `dir` is not a folder).
using Files = std::map<std::string, std::string>;
inline Files files_of(const std::filesystem::path& dir) {
  Files f;
  if (!std::filesystem::is_directory(dir)) return f;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    f[e.path().filename()] = read_text(e);
  return f;
}

/// The names of what stands directly in `dir`.
inline std::set<std::string> names_in(const std::filesystem::path& dir) {
  std::set<std::string> n;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n.insert(e.path().filename());
  return n;
}

}  // namespace iwdsim::test
