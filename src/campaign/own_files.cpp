// The files a campaign writes and reads back, read as input (campaign/own_files.hpp).
#include "campaign/own_files.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "io/diagnostics.hpp"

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

io::JsonDocument read_own_json(const fs::path& file, const std::string& what,
                               const std::string& hint, std::uintmax_t max_bytes) {
  // The reader refuses folders, fifos and devices itself; a link it would follow.
  if (not_regular(file) == "a symbolic link") {
    io::Diagnostics d;
    d.add({file.string(), "", 0, "a symbolic link, not a regular file",
           what + (hint.empty() ? "" : "; hint: " + hint)});
    throw io::InputError(d);
  }
  return io::read_json_file(file, what, hint, max_bytes);
}

}  // namespace iwdsim::campaign
