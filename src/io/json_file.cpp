// Reading JSON files back with checked access (io/json_file.hpp).
#include "io/json_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/diagnostics.hpp"
#include "io/input_file.hpp"

namespace iwdsim::io {

using Json = nlohmann::json;

TextPosition text_position(std::string_view text, std::size_t offset) {
  TextPosition p;
  const std::size_t end = std::min(offset, text.size());
  for (std::size_t i = 0; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // not a UTF-8 continuation byte: a new character
      ++p.column;
    }
  }
  return p;
}

namespace {

std::string with_hint(const JsonSource& s, std::string allowed) {
  if (!s.hint.empty()) allowed += "; hint: " + s.hint;
  return allowed;
}

[[noreturn]] void throw_one(Diagnostic d) {
  Diagnostics diag;
  diag.add(std::move(d));
  throw InputError(diag);
}

/// A character as a message shows it: 'c' when printable ASCII, else its byte value.
std::string shown_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return fmt::format("'{}'", c);
  if (c == '\n') return "a line break";
  return fmt::format("the byte 0x{:02x}", u);
}

[[noreturn]] void located(const JsonSource& source, std::string_view text, std::size_t offset,
                          const std::string& found) {
  const TextPosition p = text_position(text, offset);
  Diagnostic d{source.file, "", p.line, found, with_hint(source, source.what)};
  d.column = p.column;
  throw_one(std::move(d));
}

/// The offset of the first bracket nested deeper than `max_depth`, or npos.
std::size_t too_deep_at(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

/// The offset of `token` as a whole number token in `text` (not inside a longer one), or npos.
std::size_t number_token_at(std::string_view text, std::string_view token) {
  const auto part_of_number = [](char c) {
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
  };
  for (std::size_t at = text.find(token); at != std::string_view::npos;
       at = text.find(token, at + 1)) {
    const std::size_t end = at + token.size();
    if ((at == 0 || !part_of_number(text[at - 1])) &&
        (end == text.size() || !part_of_number(text[end])))
      return at;
  }
  return std::string_view::npos;
}

}  // namespace

void refuse_at_offset(const JsonSource& source, std::string_view text, std::size_t offset,
                      const std::string& format_name) {
  if (offset >= text.size())
    located(source, text, text.size(), "malformed " + format_name + " (it ends too early)");
  located(source, text, offset, "malformed " + format_name + " at " + shown_char(text[offset]));
}

JsonDocument parse_json_text(const std::string& text, JsonSource source) {
  if (const std::size_t at = too_deep_at(text, kMaxJsonDepth); at != std::string::npos)
    located(source, text, at, fmt::format("JSON nested more than {} deep", kMaxJsonDepth));
  Json tree;
  try {
    tree = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // e.byte: the 1-based position of the last character read, where the parse failed.
    refuse_at_offset(source, text, e.byte > 0 ? e.byte - 1 : 0, "JSON");
  } catch (const Json::out_of_range& e) {
    // Only a number beyond a double's range (e.g. 1e400) is out of range while parsing; the
    // library names the number between quotes.
    const std::string m = e.what();
    const auto b = m.find('\''), q = m.rfind('\'');
    const std::string token = b != std::string::npos && q > b ? m.substr(b + 1, q - b - 1) : "";
    const std::size_t at = token.empty() ? std::string::npos : number_token_at(text, token);
    const std::string found = "a number beyond the range of a double" +
                              (token.empty() ? std::string() : " (" + token.substr(0, 40) + ")");
    if (at != std::string::npos) located(source, text, at, found);
    throw_one({source.file, "", 0, found, with_hint(source, source.what)});
  } catch (const Json::exception&) {
    throw_one({source.file, "", 0, "malformed JSON", with_hint(source, source.what)});
  }
  return JsonDocument(std::move(tree), std::move(source));
}

JsonDocument read_json_file(const std::filesystem::path& file, const std::string& what,
                            const std::string& hint, std::uintmax_t max_bytes) {
  // read_input_file's messages read "a path to a KIND": the kind without its article.
  std::string kind = what;
  for (const char* article : {"a ", "an ", "the "})
    if (kind.rfind(article, 0) == 0) kind.erase(0, std::char_traits<char>::length(article));
  Diagnostics local;
  std::string text;
  if (!read_input_file(file, kind, max_bytes, text, local)) {
    Diagnostics d;
    for (Diagnostic item : local.items()) {
      if (!hint.empty()) item.allowed += "; hint: " + hint;
      d.add(std::move(item));
    }
    d.throw_if_any();
  }
  return parse_json_text(text, {file.string(), what, hint});
}

// ---- JsonDocument ------------------------------------------------------------------------

JsonDocument::JsonDocument(Json tree, JsonSource source)
    : tree_(std::make_shared<const Json>(std::move(tree))),
      source_(std::make_shared<const JsonSource>(std::move(source))) {}

JsonValue JsonDocument::any_root() const {
  JsonValue r(*tree_, source_);
  r.owner_ = tree_;  // the values keep the tree alive: they may outlive the document
  return r;
}

JsonValue JsonDocument::root() const {
  JsonValue r = any_root();
  if (!r.json().is_object()) r.refuse(r.describe(), source_->what + " (a JSON object)");
  return r;
}

// ---- JsonValue ---------------------------------------------------------------------------

JsonValue::JsonValue(const Json& value, std::shared_ptr<const JsonSource> source,
                     std::string key_path)
    : value_(&value), source_(std::move(source)), path_(std::move(key_path)) {}

JsonValue JsonValue::child(const Json& v, std::string path) const {
  JsonValue c(v, source_, std::move(path));
  c.owner_ = owner_;
  return c;
}

void JsonValue::refuse(const std::string& found, const std::string& allowed) const {
  const std::string a = allowed == source_->what || allowed.empty()
                            ? source_->what
                            : allowed + " (" + source_->what + ")";
  throw_one({source_->file, path_, 0, found, with_hint(*source_, a)});
}

void JsonValue::wrong_type(const std::string& allowed) const {
  refuse(describe(), allowed);
}

std::string JsonValue::describe() const {
  const Json& v = *value_;
  switch (v.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case Json::value_t::number_integer:
      return fmt::format("a number ({})", v.get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return fmt::format("a number ({})", v.get<std::uint64_t>());
    case Json::value_t::number_float:
      return fmt::format("a number ({})", v.get<double>());
    case Json::value_t::string: {
      std::string s = v.get_ref<const std::string&>();
      const bool cut = s.size() > 40;
      if (cut) s.resize(40);
      for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20) c = '?';
      return "text ('" + s + (cut ? "…" : "") + "')";
    }
    case Json::value_t::array:
      return fmt::format("a list of {} item{}", v.size(), v.size() == 1 ? "" : "s");
    case Json::value_t::object:
      return "an object";
    default:
      return "a value of no JSON type";
  }
}

bool JsonValue::has(std::string_view key) const {
  return value_->is_object() && value_->find(key) != value_->end();
}

std::optional<JsonValue> JsonValue::optional_member(std::string_view key) const {
  if (!value_->is_object()) wrong_type("an object");
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return child(*it, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

JsonValue JsonValue::member(std::string_view key) const {
  if (auto m = optional_member(key)) return *m;
  child(*value_, path_.empty() ? std::string(key) : path_ + "." + std::string(key))
      .refuse("no value (missing key)", source_->what);
}

std::string JsonValue::string() const {
  if (!value_->is_string()) wrong_type("text");
  return value_->get<std::string>();
}

double JsonValue::number() const {
  if (!value_->is_number()) wrong_type("a number");
  const double x = value_->get<double>();
  if (!std::isfinite(x)) wrong_type("a finite number");
  return x;
}

double JsonValue::number_or_null() const {
  if (value_->is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!value_->is_number()) wrong_type("a number or null");
  return number();
}

std::int64_t JsonValue::integer(std::int64_t min, std::int64_t max) const {
  const std::string allowed = fmt::format("an integer in [{}, {}]", min, max);
  const Json& v = *value_;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (max < 0 || u > static_cast<std::uint64_t>(max)) wrong_type(allowed);
    return static_cast<std::int64_t>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < min || i > max) wrong_type(allowed);
    return i;
  }
  if (v.is_number_float()) {
    // A whole number written with a fraction (3.0) is the integer; the bounds are checked in
    // double before the conversion, which would be undefined outside int64's range.
    const double x = v.get<double>();
    if (!(x == std::floor(x)) || !(x >= static_cast<double>(min)) ||
        !(x <= static_cast<double>(max)) || !(std::fabs(x) < 9.2e18))
      wrong_type(allowed);
    return static_cast<std::int64_t>(x);
  }
  wrong_type(allowed);
}

std::size_t JsonValue::size(std::size_t max) const {
  constexpr auto kLargest = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
  return static_cast<std::size_t>(integer(0, static_cast<std::int64_t>(std::min(max, kLargest))));
}

bool JsonValue::boolean() const {
  if (!value_->is_boolean()) wrong_type("true or false");
  return value_->get<bool>();
}

std::vector<JsonValue> JsonValue::array(std::size_t min_items, std::size_t max_items) const {
  if (!value_->is_array()) wrong_type("a list");
  const std::size_t n = value_->size();
  if (n < min_items || n > max_items) {
    const std::string allowed =
        min_items == max_items
            ? fmt::format("a list of {} item{}", min_items, min_items == 1 ? "" : "s")
        : max_items == static_cast<std::size_t>(-1)
            ? fmt::format("a list of at least {} item{}", min_items, min_items == 1 ? "" : "s")
            : fmt::format("a list of {} to {} items", min_items, max_items);
    wrong_type(allowed);
  }
  std::vector<JsonValue> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(child((*value_)[i], fmt::format("{}[{}]", path_, i)));
  return out;
}

std::vector<double> JsonValue::numbers(bool null_is_nan) const {
  std::vector<double> out;
  for (const JsonValue& v : array()) out.push_back(null_is_nan ? v.number_or_null() : v.number());
  return out;
}

std::vector<std::pair<std::string, JsonValue>> JsonValue::object() const {
  if (!value_->is_object()) wrong_type("an object");
  std::vector<std::pair<std::string, JsonValue>> out;
  for (auto it = value_->begin(); it != value_->end(); ++it)
    out.emplace_back(it.key(),
                     child(it.value(), path_.empty() ? it.key() : path_ + "." + it.key()));
  return out;
}

}  // namespace iwdsim::io
