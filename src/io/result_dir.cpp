// Result folders built aside and swapped in, their lock and manifest (docs/interface.md).
#include "io/result_dir.hpp"

#include <fcntl.h>
#include <openssl/evp.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "io/csv.hpp"
#include "io/diagnostics.hpp"
#include "io/input_file.hpp"
#include "io/interrupt.hpp"
#include "io/json_file.hpp"

#ifndef IWDSIM_VERSION
#define IWDSIM_VERSION "unknown"
#endif

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "iwdsim-result";
constexpr const char* kManifest = "manifest.json";
constexpr const char* kManifestKind = "manifest.json written by iwdsim";
constexpr const char* kHint =
    "hint: name a new folder with -o (a run replaces the whole folder it writes)";

[[noreturn]] void refuse(const std::string& shown, const std::string& found,
                         const std::string& allowed) {
  Diagnostics d;
  d.add({shown, "", 0, found, allowed});
  throw InputError(d);
}

std::string hex(const unsigned char* p, unsigned n) {
  static const char* digits = "0123456789abcdef";
  std::string s(2 * n, '0');
  for (unsigned i = 0; i < n; ++i) {
    s[2 * i] = digits[p[i] >> 4];
    s[2 * i + 1] = digits[p[i] & 15];
  }
  return s;
}

struct Sha256 {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx{EVP_MD_CTX_new(), EVP_MD_CTX_free};
  Sha256() {
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("SHA-256 is not available (OpenSSL)");
  }
  void add(const void* p, std::size_t n) { EVP_DigestUpdate(ctx.get(), p, n); }
  std::string hex_digest() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned n = 0;
    EVP_DigestFinal_ex(ctx.get(), md, &n);
    return hex(md, n);
  }
};

/// Absolute, normal, symlinks of the last component followed; no trailing separator.
fs::path normal_target(const fs::path& target) {
  fs::path p = fs::absolute(target).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::error_code ec;
  if (fs::is_symlink(p, ec)) p = fs::weakly_canonical(p);
  return p;
}

std::string hidden(const fs::path& target, const std::string& what) {
  return "." + target.filename().string() + ".iwdsim-" + what;
}

bool pid_alive(long pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

/// The files of iwdsim's results before manifests (such a folder is still replaced).
bool legacy_name(const std::string& n) {
  static const std::set<std::string> names = {"summary.json",     "timeseries.csv", "route.csv",
                                              "requirements.csv", "report.html",    "inputs.csv"};
  if (names.count(n)) return true;
  const auto dot = n.rfind(".tmp");
  return dot != std::string::npos && dot + 4 == n.size() && names.count(n.substr(0, dot));
}

/// "'NAME'" or "'NAME' and N more": the first of `v` (sorted) and how many follow.
std::string listing(const std::vector<std::string>& v) {
  std::string s = "'" + v.front() + "'";
  if (v.size() > 1) s += " and " + std::to_string(v.size() - 1) + " more";
  return s;
}

/// Why `target` may not be replaced ("" when it may): absent, empty, or an iwdsim result that
/// holds nothing its manifest does not list. A manifest.json that is not a regular file (a fifo,
/// a folder, a device) is refused at once, unopened, with InputError naming it below `shown`
/// (the folder as the user named it).
std::string why_not_replaceable(const fs::path& target, const fs::path& shown) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return "";
  if (!fs::is_directory(st)) return "a file, not a folder";
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(target)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  if (names.empty()) return "";
  if (std::find(names.begin(), names.end(), kManifest) != names.end()) {
    const std::optional<JsonDocument> doc = read_manifest(target, kHint, shown);
    if (!doc) return "a manifest.json that is not iwdsim's (not JSON)";
    return manifest_refusal(*doc, names);
  }
  std::vector<std::string> extra;
  for (const auto& n : names)
    if (!legacy_name(n)) extra.push_back(n);
  if (extra.empty() && std::find(names.begin(), names.end(), "summary.json") != names.end())
    return "";  // an iwdsim result from before manifests
  if (extra.empty()) extra = names;
  return "a folder that iwdsim did not write (it holds " + listing(extra) + ", no manifest.json)";
}

void remove_stale_folders(const fs::path& target) {
  const std::string tmp = hidden(target, "tmp-"), old = hidden(target, "old-");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string n = e.path().filename();
    // The lock is held: no other process is building this folder, so these are left over.
    if (n.rfind(tmp, 0) == 0 || n.rfind(old, 0) == 0) fs::remove_all(e.path(), ec);
  }
}

nlohmann::json file_entry(const fs::path& file) {
  return {{"sha256", sha256_file(file)}, {"size_bytes", fs::file_size(file)}};
}

}  // namespace

std::optional<JsonDocument> read_manifest(const fs::path& dir, const std::string& hint,
                                          const fs::path& shown_dir) {
  const fs::path file = dir / kManifest;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return std::nullopt;
  if (auto problem = input_file_problem(file, kManifestKind, kMaxJsonBytes)) {
    if (!shown_dir.empty()) problem->file = (shown_dir / kManifest).string();
    if (!hint.empty()) problem->allowed += "; " + hint;
    Diagnostics d;
    d.add(std::move(*problem));
    throw InputError(d);
  }
  try {
    return read_json_file(file, std::string("a ") + kManifestKind);
  } catch (const InputError&) {
    return std::nullopt;  // damaged, or replaced after the check: not a manifest of iwdsim's
  }
}

std::string manifest_refusal(const JsonDocument& manifest, const std::vector<std::string>& names) {
  const JsonValue m = manifest.any_root();
  const bool object = m.json().is_object();
  const auto format = object ? m.optional_member("format") : std::nullopt;
  const auto files = object ? m.optional_member("files") : std::nullopt;
  if (!format || !format->json().is_string() || format->string() != kFormat || !files ||
      !files->json().is_object())
    return "a manifest.json that is not iwdsim's";
  std::vector<std::string> extra;
  for (const auto& n : names)
    if (n != kManifest && !files->has(n)) extra.push_back(n);
  if (!extra.empty())
    return "an iwdsim result that also holds " + listing(extra) + ", which iwdsim did not write";
  return "";
}

fs::path temp_beside(const fs::path& file) {
  const fs::path p = fs::absolute(file);
  return p.parent_path() / (hidden(p, "tmp-") + std::to_string(::getpid()));
}

void remove_stale_temps(const fs::path& file) {
  const fs::path p = fs::absolute(file);
  const std::string prefix = hidden(p, "tmp-");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p.parent_path(), ec)) {
    const std::string n = e.path().filename();
    if (n.rfind(prefix, 0) != 0 || !e.is_regular_file(ec)) continue;
    const std::string pid = n.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!pid_alive(std::stol(pid))) fs::remove(e.path(), ec);
  }
}

std::string sha256_hex(std::string_view bytes) {
  Sha256 h;
  h.add(bytes.data(), bytes.size());
  return h.hex_digest();
}

std::string sha256_file(const fs::path& file) {
  // Opened without blocking and checked on the descriptor: a fifo swapped in for a file the
  // caller saw as regular is refused, never waited on.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot read " + file.string() + " as a regular file");
  }
  Sha256 h;
  std::vector<char> buf(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      throw std::runtime_error("cannot read " + file.string());
    }
    if (n == 0) break;
    h.add(buf.data(), static_cast<std::size_t>(n));
  }
  ::close(fd);
  return h.hex_digest();
}

ResultLock::ResultLock(const fs::path& target_in, const std::string& shown) {
  const fs::path target = normal_target(target_in);
  file_ = target.parent_path() / hidden(target, "lock");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot open the lock file " + file_.string());
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::read(fd, buf, sizeof buf - 1);
      ::close(fd);
      const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
      refuse(shown,
             "a folder in use by another iwdsim" +
                 (pid.empty() ? std::string() : " (process " + pid + ")") + ", which holds " +
                 file_.filename().string(),
             "a folder no other run is writing into; hint: wait for that run to end, or name "
             "another folder with -o");
    }
    // The holder before us may have removed the file after we opened it: lock the file that
    // is there now.
    struct stat a {
    }, b{};
    if (::fstat(fd, &a) == 0 && ::stat(file_.c_str(), &b) == 0 && a.st_ino == b.st_ino &&
        a.st_dev == b.st_dev) {
      fd_ = fd;
      const std::string pid = std::to_string(::getpid());
      if (::ftruncate(fd_, 0) == 0 && ::write(fd_, pid.data(), pid.size()) < 0) {
        // the pid is only for the message of a refused run
      }
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error("cannot lock " + file_.string());
}

ResultLock::~ResultLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still holding the lock (see the inode check above)
  ::close(fd_);
}

ResultDir::ResultDir(const fs::path& target) : shown_(target), target_(normal_target(target)) {
  const std::string shown = shown_.string();
  if (target_.parent_path() == target_ || target_.filename().empty())
    refuse(shown, "the root folder", std::string("a folder below it; ") + kHint);
  const std::string why = why_not_replaceable(target_, shown_);
  if (!why.empty())
    refuse(shown, why,
           std::string("an absent or empty folder, or an earlier iwdsim result; ") + kHint);
  fs::create_directories(target_.parent_path());
  lock_ = std::make_unique<ResultLock>(target_, shown);
  // Checked again under the lock: another run may have just finished into it.
  const std::string why2 = why_not_replaceable(target_, shown_);
  if (!why2.empty())
    refuse(shown, why2,
           std::string("an absent or empty folder, or an earlier iwdsim result; ") + kHint);
  remove_stale_folders(target_);
  tmp_ = target_.parent_path() / (hidden(target_, "tmp-") + std::to_string(::getpid()));
  fs::create_directory(tmp_);
}

ResultDir::~ResultDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void ResultDir::commit(const std::string& run_id, const std::string& command) {
  write_file_atomic(tmp_ / kManifest, make_manifest(tmp_, run_id, command).dump(2) + "\n");
  checkpoint("swap");
  // From here on a signal no longer undoes the run: the swap is one step (or two renames).
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(tmp_, target_);
    committed_ = true;
    return;
  }
  if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(tmp_, ec);  // the previous result, now under the temporary name
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw std::runtime_error("cannot swap " + tmp_.string() + " into " + target_.string());
  // A file system without exchange: the previous result steps aside, the new one takes its
  // place, the previous one is removed.
  const fs::path old =
      target_.parent_path() / (hidden(target_, "old-") + std::to_string(::getpid()));
  fs::rename(target_, old);
  try {
    fs::rename(tmp_, target_);
  } catch (...) {
    fs::rename(old, target_, ec);
    throw;
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

std::string run_id(const std::string& command, const sim::Scenario& s) {
  return sha256_hex("iwdsim " + std::string(IWDSIM_VERSION) + "\ncommand " + command + "\nseed " +
                    std::to_string(s.seed) + "\n" + s.resolved);
}

nlohmann::json make_manifest(const fs::path& dir, const std::string& run_id,
                             const std::string& command) {
  nlohmann::json files = nlohmann::json::object();
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename();
    if (n == kManifest || !e.is_regular_file()) continue;
    files[n] = file_entry(e.path());
  }
  return {{"format", kFormat},  {"format_version", 1}, {"iwdsim", IWDSIM_VERSION},
          {"command", command}, {"run_id", run_id},    {"files", files}};
}

nlohmann::json verify_manifest(const fs::path& dir, const std::string& rebuilt) {
  const std::string shown = dir.string();
  // Read through io/json_file.hpp: a fifo or folder there is refused at once, a damaged file by
  // line and column or key path.
  std::error_code exists_ec;
  if (!fs::exists(fs::symlink_status(dir / kManifest, exists_ec)))
    refuse((dir / kManifest).string(), "no such file",
           "the manifest of a folder written by `iwdsim run` or `iwdsim drive`; hint: run the "
           "scenario again to get one");
  const JsonDocument doc =
      read_json_file(dir / kManifest, "the manifest.json iwdsim writes (docs/interface.md)");
  const JsonValue root = doc.root();
  if (root.member("format").string() != kFormat)
    root.member("format").refuse(root.member("format").describe(),
                                 std::string("\"") + kFormat + "\"");
  for (const auto& [name, entry] : root.member("files").object()) {
    (void)entry.member("size_bytes").size(static_cast<std::size_t>(-1));
    (void)entry.member("sha256").string();
  }
  nlohmann::json m = doc.tree();
  Diagnostics d;
  const auto& files = m["files"];
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename();
    if (n == kManifest || files.contains(n)) continue;
    d.add({(dir / n).string(), "", 0, "a file that manifest.json does not list (not of this run)",
           "only the run's files; hint: remove it, or run again into a new folder"});
  }
  for (const auto& [n, want] : files.items()) {
    if (n == rebuilt) continue;
    const fs::path f = dir / n;
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) {
      d.add({f.string(), "", 0, "no such file (manifest.json lists it)",
             "the run's files as it wrote them; hint: run the scenario again"});
      continue;
    }
    const auto size = fs::file_size(f);
    const std::string sha = sha256_file(f);
    if (size != want.value("size_bytes", std::uintmax_t{0}) || sha != want.value("sha256", ""))
      d.add({f.string(), "", 0,
             "SHA-256 " + sha.substr(0, 12) + "… (" + std::to_string(size) +
                 " bytes), not what manifest.json lists",
             "the file as the run wrote it; hint: run the scenario again"});
  }
  d.throw_if_any();
  return m;
}

void update_manifest(const fs::path& dir, nlohmann::json manifest, const std::string& name) {
  manifest["files"][name] = file_entry(dir / name);
  write_file_atomic(dir / kManifest, manifest.dump(2) + "\n");
}

}  // namespace iwdsim::io
