// Output paths checked before any work (docs/interface.md, "Errors").
#include "io/output_path.hpp"

#include <fmt/format.h>
#include <limits.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "io/diagnostics.hpp"

namespace iwdsim::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& shown, const std::string& found,
                         const std::string& allowed, const std::string& option) {
  Diagnostics d;
  d.add({shown, "", 0, found, allowed + "; hint: name another path with " + option});
  throw InputError(d);
}

// Temporary names beside a target are ".NAME.iwdsim-tmp-PID" (io::temp_beside).
constexpr std::size_t kTempNameExtra = 32;

// The checks both kinds of output share; returns the absolute, normal target.
// `option` is the command-line option that named the path (the hint names it).
fs::path check_common(const fs::path& target, const std::string& shown, const char* what,
                      const std::string& option) {
  if (target.empty())
    refuse("''", "an empty output path", std::string("a path to ") + what, option);
  std::error_code ec;
  fs::path p = fs::absolute(target, ec).lexically_normal();
  if (ec) refuse(shown, "a path that cannot be resolved (" + ec.message() + ")", what, option);
  if (p.filename().empty()) p = p.parent_path();
  if (p.string().size() + kTempNameExtra >= PATH_MAX)
    refuse(shown, fmt::format("a path of {} characters", p.string().size()),
           fmt::format("a path of fewer than {} characters", PATH_MAX - kTempNameExtra), option);
  for (const auto& part : p)
    if (part.string().size() + kTempNameExtra > NAME_MAX)
      refuse(shown, fmt::format("a name of {} characters", part.string().size()),
             fmt::format("names of at most {} characters (the file system's limit, less room "
                         "for iwdsim's temporary names)",
                         NAME_MAX - kTempNameExtra),
             option);
  // The nearest ancestor that exists must be a folder this user may create entries in.
  fs::path up = p.parent_path();
  while (!up.empty() && !fs::exists(fs::symlink_status(up, ec)) && up != up.parent_path())
    up = up.parent_path();
  if (!fs::is_directory(up, ec))
    refuse(shown, "a path through '" + up.string() + "', which is not a folder",
           std::string("a path to ") + what + " below a folder", option);
  if (::access(up.c_str(), W_OK | X_OK) != 0)
    refuse(shown,
           fmt::format("a path in '{}', which this user cannot write ({})", up.string(),
                       std::strerror(errno)),
           std::string("a path to ") + what + " in a writable folder", option);
  return p;
}

}  // namespace

void check_output_folder(const fs::path& dir) {
  const fs::path p = check_common(dir, dir.string(), "an output folder", "-o");
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st) && ::access(p.c_str(), W_OK | X_OK) != 0)
    refuse(dir.string(), fmt::format("a folder this user cannot write ({})", std::strerror(errno)),
           "an output folder iwdsim may replace (writable)", "-o");
}

void check_output_file(const fs::path& file, const std::string& option) {
  const fs::path p = check_common(file, file.string(), "an output file", option);
  std::error_code ec;
  if (fs::is_directory(fs::status(p, ec)))
    refuse(file.string(), "a folder (" + option + " names a file)", "a path to an output file",
           option);
}

}  // namespace iwdsim::io
