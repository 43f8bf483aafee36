// The files a campaign writes and reads back (docs/campaigns.md §3): campaign-state.json, the job
// records in rows/, an earlier merge's campaign.json. Each may be damaged (a full disk, an edit,
// a crash of another program) or foreign, so each is read as input: a regular file of bounded
// size (not a symbolic link: iwdsim writes them in place), parsed with its line and column told,
// every key checked for presence and type. A problem is io::InputError (exit status 2) naming
// the file and the key.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace iwdsim::campaign {

/// A JSON file iwdsim wrote, read back: its object and where it came from, for the messages.
class OwnJson {
 public:
  /// Reads `file`, at most `max_bytes` bytes; `what` says what it should be ("the campaign's
  /// state, as iwdsim campaign writes it"). Refuses anything but a regular file holding one JSON
  /// object.
  OwnJson(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes);
  /// The same from text in memory (records sent over MPI; fuzz targets), `shown` as its name.
  OwnJson(const std::string& text, const std::string& shown, const std::string& what);

  const nlohmann::json& root() const { return j_; }
  const std::string& shown() const { return shown_; }

  /// The value of `key_path` (dotted: histogram.seconds) in `obj`; refused when missing.
  const nlohmann::json& at(const nlohmann::json& obj, const std::string& key_path,
                           const std::string& key) const;
  /// Typed values of `key` in `obj` (key_path its full path, for the message); refused when
  /// missing or of another type.
  std::string string(const nlohmann::json& obj, const std::string& key_path,
                     const std::string& key) const;
  std::uint64_t unsigned_integer(const nlohmann::json& obj, const std::string& key_path,
                                 const std::string& key, std::uint64_t max) const;
  /// A finite number; `null_is_nan`: null reads as NaN (a figure with no value).
  double number(const nlohmann::json& obj, const std::string& key_path, const std::string& key,
                bool null_is_nan = false) const;
  /// The same of a value already found (an array's element).
  double number_of(const nlohmann::json& v, const std::string& key_path,
                   bool null_is_nan = false) const;
  std::uint64_t unsigned_of(const nlohmann::json& v, const std::string& key_path,
                            std::uint64_t max) const;

  /// Refuses with `found` at `key_path` of this file.
  [[noreturn]] void refuse(const std::string& key_path, const std::string& found) const;

 private:
  void parse(const std::string& text);
  std::string shown_, what_;
  nlohmann::json j_;
};

/// What a JSON value is, for a message: "a string", "the number -1", "null", ...
std::string describe_json(const nlohmann::json& v);

/// Why `p` is not a regular file, as lstat sees it ("a fifo (named pipe)", "a symbolic link",
/// "a folder"); "" when it is one, "absent" when there is nothing.
std::string not_regular(const std::filesystem::path& p);

}  // namespace iwdsim::campaign
