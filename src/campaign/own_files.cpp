// The files a campaign writes and reads back, read as input (campaign/own_files.hpp).
#include "campaign/own_files.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "io/diagnostics.hpp"
#include "io/input_file.hpp"

namespace iwdsim::campaign {

namespace fs = std::filesystem;

std::string not_regular(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0)
    return errno == ENOENT || errno == ENOTDIR
               ? "absent"
               : fmt::format("a path that cannot be read ({})", std::strerror(errno));
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISDIR(st.st_mode)) return "a folder";
  if (S_ISFIFO(st.st_mode)) return "a fifo (named pipe)";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  return "a special file";
}

std::string describe_json(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: {
      const std::string s = v.get<std::string>();
      return s.size() <= 40 ? "the string '" + s + "'"
                            : "a string of " + std::to_string(s.size()) + " characters";
    }
    case nlohmann::json::value_t::array:
      return fmt::format("a list of {}", v.size());
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "the number " + v.dump();
    default:
      return "a value that is not JSON data";
  }
}

OwnJson::OwnJson(const fs::path& file, const std::string& what, std::uintmax_t max_bytes)
    : shown_(file.string()), what_(what) {
  const std::string kind = not_regular(file);
  if (!kind.empty()) refuse("", kind == "absent" ? "no file" : kind + ", not a regular file");
  io::Diagnostics d;
  std::string text;
  if (!io::read_input_file(file, "file", max_bytes, text, d)) {
    io::Diagnostic first = d.items().front();
    first.allowed = what_;
    io::Diagnostics out;
    out.add(first);
    throw io::InputError(out);
  }
  parse(text);
}

OwnJson::OwnJson(const std::string& text, const std::string& shown, const std::string& what)
    : shown_(shown), what_(what) {
  parse(text);
}

void OwnJson::parse(const std::string& text) {
  try {
    j_ = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // The byte nlohmann stopped at, as line and column (1-based).
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    int line = 1;
    std::size_t col = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    io::Diagnostics d;
    d.add({shown_, "", line,
           text.empty()
               ? std::string("an empty file")
               : fmt::format("malformed JSON at column {} (it ends, or is not JSON, there)", col),
           what_});
    throw io::InputError(d);
  }
  if (!j_.is_object()) refuse("", describe_json(j_) + ", not a JSON object");
}

void OwnJson::refuse(const std::string& key_path, const std::string& found) const {
  io::Diagnostics d;
  d.add({shown_, key_path, 0, found, what_});
  throw io::InputError(d);
}

const nlohmann::json& OwnJson::at(const nlohmann::json& obj, const std::string& key_path,
                                  const std::string& key) const {
  if (!obj.is_object()) refuse(key_path, describe_json(obj) + " where an object was expected");
  const auto it = obj.find(key);
  if (it == obj.end()) refuse(key_path, "no value (missing key)");
  return *it;
}

std::string OwnJson::string(const nlohmann::json& obj, const std::string& key_path,
                            const std::string& key) const {
  const nlohmann::json& v = at(obj, key_path, key);
  if (!v.is_string()) refuse(key_path, describe_json(v) + ", not a string");
  return v.get<std::string>();
}

std::uint64_t OwnJson::unsigned_of(const nlohmann::json& v, const std::string& key_path,
                                   std::uint64_t max) const {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    refuse(key_path, describe_json(v) + ", not a whole number >= 0");
  const std::uint64_t x = v.get<std::uint64_t>();
  if (x > max) refuse(key_path, fmt::format("{} (more than {})", x, max));
  return x;
}

std::uint64_t OwnJson::unsigned_integer(const nlohmann::json& obj, const std::string& key_path,
                                        const std::string& key, std::uint64_t max) const {
  return unsigned_of(at(obj, key_path, key), key_path, max);
}

double OwnJson::number_of(const nlohmann::json& v, const std::string& key_path,
                          bool null_is_nan) const {
  if (null_is_nan && v.is_null()) return std::nan("");
  if (!v.is_number()) refuse(key_path, describe_json(v) + ", not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) refuse(key_path, describe_json(v) + ", not a finite number");
  return x;
}

double OwnJson::number(const nlohmann::json& obj, const std::string& key_path,
                       const std::string& key, bool null_is_nan) const {
  return number_of(at(obj, key_path, key), key_path, null_is_nan);
}

}  // namespace iwdsim::campaign
