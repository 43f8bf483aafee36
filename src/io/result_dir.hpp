// The output folder of a run (docs/interface.md, "The output folder"): built in a private
// temporary folder beside the target and swapped in whole at the end, under a lock, with a
// manifest.json that lists every file with its SHA-256 and size. An interrupted or failed run
// leaves the previous result as it was; a folder iwdsim did not write is never replaced.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/json_file.hpp"
#include "sim/scenario.hpp"

namespace iwdsim::io {

/// `DIR/.NAME.iwdsim-tmp-PID`: a temporary name beside `file`, private to this process.
std::filesystem::path temp_beside(const std::filesystem::path& file);

/// Removes the temporary files `.NAME.iwdsim-tmp-PID` beside `file` whose process has ended.
void remove_stale_temps(const std::filesystem::path& file);

/// SHA-256 of bytes / of a file's bytes, lower-case hex (OpenSSL EVP).
std::string sha256_hex(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& file);

/// The exclusive lock of a result folder: flock(2) on `.NAME.iwdsim-lock` beside it, released by
/// the kernel when the process ends, however it ends. The file is removed on release.
class ResultLock {
 public:
  /// Throws InputError (exit status 2) when another process holds the lock.
  explicit ResultLock(const std::filesystem::path& target, const std::string& shown);
  ~ResultLock();
  ResultLock(const ResultLock&) = delete;
  ResultLock& operator=(const ResultLock&) = delete;

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

/// A run's result folder under construction.
class ResultDir {
 public:
  /// Checks that `target` is absent, an empty folder or an earlier iwdsim result (its
  /// manifest.json lists everything it holds), else throws InputError naming the folder and why;
  /// takes the lock; removes the temporary folders of killed runs; creates the temporary folder.
  explicit ResultDir(const std::filesystem::path& target);
  /// Removes the temporary folder unless committed, and releases the lock.
  ~ResultDir();
  ResultDir(const ResultDir&) = delete;
  ResultDir& operator=(const ResultDir&) = delete;

  /// Where the writers write: the temporary folder.
  const std::filesystem::path& path() const { return tmp_; }
  /// The folder as the user named it.
  const std::filesystem::path& target() const { return shown_; }

  /// Writes manifest.json, then swaps the folder in (renameat2 RENAME_EXCHANGE: one atomic
  /// step; two renames where the file system cannot exchange) and removes the previous result.
  void commit(const std::string& run_id, const std::string& command);

 private:
  std::filesystem::path shown_, target_, tmp_;
  std::unique_ptr<ResultLock> lock_;
  bool committed_ = false;
};

/// DIR/manifest.json parsed (io/json_file.hpp), or nullopt when there is none or it is not JSON.
/// Anything but a regular file in its place (a fifo, a folder, a device, a dangling link) is
/// refused at once, unopened: InputError naming the file (below `shown_dir` when given: the folder
/// as the user named it), with `hint` appended ("" for none).
std::optional<JsonDocument> read_manifest(const std::filesystem::path& dir, const std::string& hint,
                                          const std::filesystem::path& shown_dir = {});

/// Why a folder holding the entries `names` (file names, sorted) and the manifest.json parsed as
/// `manifest` may not be replaced by a run ("" when it may): a manifest that is not iwdsim's
/// (not an object, no "format": "iwdsim-result", no "files" object), or a name it does not list.
/// What ResultDir checks of a folder's manifest, every key read with checked access (also the
/// entry point of fuzz/fuzz_manifest.cpp).
std::string manifest_refusal(const JsonDocument& manifest, const std::vector<std::string>& names);

/// The run id: SHA-256 of the command, iwdsim's version, the seed and the resolved scenario
/// (sim::Scenario::resolved). No clock: identical runs have identical ids.
std::string run_id(const std::string& command, const sim::Scenario& s);

/// manifest.json of the files in `dir`.
nlohmann::json make_manifest(const std::filesystem::path& dir, const std::string& run_id,
                             const std::string& command);

/// Checks `dir` against its manifest.json; throws InputError with one line per file that is not
/// listed, missing, or whose size or SHA-256 differs. `rebuilt` (report.html) may be missing or
/// differ: the caller writes it anew. Returns the manifest.
nlohmann::json verify_manifest(const std::filesystem::path& dir, const std::string& rebuilt);

/// Writes `manifest` with the entry of `name` hashed anew (after `iwdsim report`).
void update_manifest(const std::filesystem::path& dir, nlohmann::json manifest,
                     const std::string& name);

}  // namespace iwdsim::io
