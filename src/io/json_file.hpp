// The JSON files iwdsim writes and reads back (summary.json, manifest.json, campaign.json, the
// campaign's state and job records): every read goes through here (docs/architecture.md, "The
// formats kit"). A file is checked as an input file is (a regular file of bounded size, opened
// without blocking: io/input_file.hpp), parsed with its nesting bounded, and a malformed one is
// told as `FILE:LINE:COLUMN: found malformed JSON ...`. Its values are then read through
// `JsonValue`, whose typed getters refuse a missing key or a value of the wrong type with
// io::InputError naming the file and the key path (exit status 2), so that no library text and
// no unchecked access (`operator[]` on a const json) reaches a damaged or foreign file.
//
// Use:
//   const io::JsonDocument doc = io::read_json_file(dir / "campaign-state.json",
//                                                    "a campaign-state.json of iwdsim campaign");
//   const io::JsonValue s = doc.root();                    // checked: an object
//   const std::string plan = s.member("plan").string();    // missing or not text: refused
//   const auto shard = s.member("shard").array(2, 2);      // exactly two items
//   const auto index = shard[0].size(1000);                // an integer in [0, 1000]
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace iwdsim::io {

/// JSON files read back: at most 64 MiB (unless the caller gives another limit), nested at most
/// 64 deep.
inline constexpr std::uintmax_t kMaxJsonBytes = 64u << 20;
inline constexpr int kMaxJsonDepth = 64;

/// A 1-based line and column (in characters: a UTF-8 sequence counts once) of a text.
struct TextPosition {
  int line = 1;
  int column = 1;
};

/// The line and column of byte `offset` (0-based) of `text`; an offset at or past the end gives
/// the position just after the last character.
TextPosition text_position(std::string_view text, std::size_t offset);

/// Where the values of a JSON document came from, for the refusals: the file as shown to the
/// user, what it must be ("a summary.json written by iwdsim run", with its article) and a hint
/// appended to every refusal ("run the scenario again"; "" for none).
struct JsonSource {
  std::string file;
  std::string what;
  std::string hint;
};

/// One value of a JSON document with its key path ("" for the root; "shard[1]",
/// "figures.mean"). A value of a JsonDocument keeps the document's tree alive; one made with the
/// public constructor refers to `value`, which must outlive it. Every getter
/// throws io::InputError (file, key path, what was found, what is allowed) when the value is not
/// what it asks for.
class JsonValue {
 public:
  JsonValue(const nlohmann::json& value, std::shared_ptr<const JsonSource> source,
            std::string key_path = "");

  const nlohmann::json& json() const { return *value_; }
  const std::string& key_path() const { return path_; }
  const JsonSource& source() const { return *source_; }

  /// The member `key` of this object; refused when this is not an object or has no `key`.
  JsonValue member(std::string_view key) const;
  /// The member `key`, nullopt when absent (refused when this is not an object).
  std::optional<JsonValue> optional_member(std::string_view key) const;
  /// Whether this is an object with a member `key`.
  bool has(std::string_view key) const;

  /// Text.
  std::string string() const;
  /// A number (an integer is one too): refused when null, not a number or not finite.
  double number() const;
  /// A number, or NaN for null (iwdsim writes a missing figure as null: io/number_format.hpp).
  double number_or_null() const;
  /// An integer in [min, max] (a number with a fraction is refused).
  std::int64_t integer(std::int64_t min, std::int64_t max) const;
  /// A count or index: an integer in [0, max].
  std::size_t size(std::size_t max) const;
  bool boolean() const;
  /// This array's items, refused when not an array or of fewer than `min_items` or more than
  /// `max_items` items.
  std::vector<JsonValue> array(std::size_t min_items = 0,
                               std::size_t max_items = static_cast<std::size_t>(-1)) const;
  /// This array's items as numbers (number()), or with `null_is_nan` as number_or_null().
  std::vector<double> numbers(bool null_is_nan = false) const;
  /// This object's members, sorted by key (as nlohmann::json keeps them).
  std::vector<std::pair<std::string, JsonValue>> object() const;

  /// Throws io::InputError for this value: `found` and `allowed` as in io::Diagnostic (the
  /// source's hint is appended to `allowed`).
  [[noreturn]] void refuse(const std::string& found, const std::string& allowed) const;
  /// "a number (3.5)", "text ('abc')", "null", "a list of 2 items", "an object": what this is.
  std::string describe() const;

 private:
  JsonValue child(const nlohmann::json& v, std::string path) const;
  [[noreturn]] void wrong_type(const std::string& allowed) const;

  friend class JsonDocument;
  const nlohmann::json* value_;
  std::shared_ptr<const JsonSource> source_;
  std::shared_ptr<const nlohmann::json> owner_;  ///< the document's tree (null: the caller's)
  std::string path_;
};

/// A parsed JSON file: owns the tree the values refer to.
class JsonDocument {
 public:
  JsonDocument(nlohmann::json tree, JsonSource source);
  /// The root value, which must be an object (refused otherwise).
  JsonValue root() const;
  /// The root value, of any type.
  JsonValue any_root() const;
  /// The whole tree (to keep or to pass on unchanged, as the report does with summary.json).
  const nlohmann::json& tree() const { return *tree_; }
  const JsonSource& source() const { return *source_; }

 private:
  std::shared_ptr<const nlohmann::json> tree_;  ///< shared with the values taken from it
  std::shared_ptr<const JsonSource> source_;
};

/// Parses `text` (the contents of `source.file`, or what came over MPI): malformed JSON, a
/// number beyond a double or nesting deeper than kMaxJsonDepth is refused with io::InputError on
/// one located line, `FILE:LINE:COLUMN: found malformed JSON at 'c'; allowed WHAT`.
JsonDocument parse_json_text(const std::string& text, JsonSource source);

/// Reads a JSON file: refused at once (never blocking) when it is absent, not a regular file
/// (a folder, fifo, device, socket), unreadable or larger than `max_bytes`; then parse_json_text.
/// `what` is what the file must be, with its article ("a campaign-state.json written by iwdsim
/// campaign"), `hint` what to do about a refusal ("" for none).
JsonDocument read_json_file(const std::filesystem::path& file, const std::string& what,
                            const std::string& hint = "", std::uintmax_t max_bytes = kMaxJsonBytes);

/// The located diagnostic of a text that failed to parse at byte `offset` (0-based; at or past
/// the end: the text ends too early), as parse_json_text throws it. Shared by every reader of a
/// text format that knows only a byte offset.
[[noreturn]] void refuse_at_offset(const JsonSource& source, std::string_view text,
                                   std::size_t offset, const std::string& format_name);

}  // namespace iwdsim::io
