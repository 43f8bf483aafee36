// Input files: regular files of bounded size only (docs/interface.md, "Errors").
#include "io/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace iwdsim::io {

namespace {

std::string kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a folder";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a fifo (named pipe)";
  if (S_ISSOCK(m)) return "a socket";
  return "a special file";
}

std::string size_text(std::uintmax_t n) {
  return n % (1u << 20) == 0 ? fmt::format("{} MiB", n >> 20) : fmt::format("{} bytes", n);
}

}  // namespace

std::optional<Diagnostic> input_file_problem(const std::filesystem::path& path,
                                             const std::string& kind,
                                             std::optional<std::uintmax_t> max_bytes) {
  const std::string shown = path.string();
  if (path.empty()) return Diagnostic{"''", "", 0, "an empty file name", "a path to a " + kind};
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR)
      return Diagnostic{shown, "", 0, "no readable file", "a path to an existing " + kind};
    return Diagnostic{shown, "", 0,
                      fmt::format("a path that cannot be read ({})", std::strerror(errno)),
                      "a path to a readable " + kind};
  }
  if (!S_ISREG(st.st_mode))
    return Diagnostic{shown, "", 0, kind_of(st.st_mode) + ", not a regular file",
                      "a path to a " + kind + " (a regular file)"};
  if (::access(path.c_str(), R_OK) != 0)
    return Diagnostic{shown, "", 0,
                      fmt::format("a file that cannot be read ({})", std::strerror(errno)),
                      "a readable " + kind};
  if (max_bytes && static_cast<std::uintmax_t>(st.st_size) > *max_bytes)
    return Diagnostic{
        shown, "", 0, fmt::format("a file of {} bytes", st.st_size),
        fmt::format("a {} of at most {} ({} bytes)", kind, size_text(*max_bytes), *max_bytes)};
  return std::nullopt;
}

bool read_input_file(const std::filesystem::path& path, const std::string& kind,
                     std::uintmax_t max_bytes, std::string& text, Diagnostics& diag) {
  if (auto p = input_file_problem(path, kind, max_bytes)) {
    diag.add(std::move(*p));
    return false;
  }
  // Opened without blocking (a fifo swapped in after the check must not hang the command) and
  // checked again on the descriptor.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) ::close(fd);
    diag.add({path.string(), "", 0, "a file that cannot be read as a regular file",
              "a path to a readable " + kind});
    return false;
  }
  text.clear();
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      diag.add({path.string(), "", 0, fmt::format("a read error ({})", std::strerror(errno)),
                "a readable " + kind});
      ::close(fd);
      return false;
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) {  // grew after the check
      ::close(fd);
      diag.add({path.string(), "", 0, fmt::format("a file of more than {} bytes", max_bytes),
                fmt::format("a {} of at most {} bytes", kind, max_bytes)});
      return false;
    }
  }
  ::close(fd);
  return true;
}

}  // namespace iwdsim::io
