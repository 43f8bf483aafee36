// The one CSV reader, numeric CSV tables and atomic file writing (docs/model.md §6.3,
// docs/interface.md).
#include "io/csv.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/input_file.hpp"
#include "io/result_dir.hpp"

namespace iwdsim::io {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

// ---- CsvReader ---------------------------------------------------------------------------

CsvReader::CsvReader(const std::filesystem::path& file, std::string kind, Diagnostics& diag)
    : CsvReader(file, std::move(kind), diag, Options{}) {}

CsvReader::CsvReader(const std::filesystem::path& file, std::string kind, Diagnostics& diag,
                     Options options)
    : name_(file.string()), kind_(std::move(kind)), diag_(diag), opt_(options) {
  if (auto p = input_file_problem(file, kind_, std::nullopt)) {
    diag_.add(std::move(*p));
    failed_ = true;
    return;
  }
  // Opened without blocking (a fifo swapped in after the check must not hang the command) and
  // checked again on the descriptor.
  fd_ = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st {};
  if (fd_ < 0 || ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    problem(0, "a file that cannot be read as a regular file", "a path to a readable " + kind_);
    return;
  }
  buf_.resize(1 << 16);
}

CsvReader::~CsvReader() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvReader::problem(int line, std::string found, std::string allowed) {
  diag_.add({name_, "", line, std::move(found), std::move(allowed)});
  failed_ = true;
}

bool CsvReader::fill() {
  if (at_end_ || failed_) return false;
  for (;;) {
    const ssize_t n = ::read(fd_, buf_.data(), buf_.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      problem(0, fmt::format("a read error ({})", std::strerror(errno)), "a readable " + kind_);
      return false;
    }
    pos_ = 0;
    end_ = static_cast<std::size_t>(n);
    if (n == 0) at_end_ = true;
    if (!started_) {  // a UTF-8 byte-order mark (as some editors write) is not part of the text
      started_ = true;
      if (end_ >= 3 && std::memcmp(buf_.data(), "\xEF\xBB\xBF", 3) == 0) pos_ = 3;
    }
    return pos_ < end_;
  }
}

int CsvReader::peek() {
  if (pos_ >= end_ && !fill()) return -1;
  return static_cast<unsigned char>(buf_[pos_]);
}

int CsvReader::get() {
  const int c = peek();
  if (c >= 0) ++pos_;
  return c;
}

bool CsvReader::next(std::vector<std::string>& fields) {
  if (fd_ < 0 || failed_) return false;
  for (;;) {
    fields.clear();
    start_line_ = line_;
    int c = get();
    if (c < 0) return false;
    if (opt_.comments && c == '#') {  // a comment line
      while (c >= 0 && c != '\n') c = get();
      ++line_;
      continue;
    }
    std::size_t bytes = 0;
    bool quoted = false, was_quoted = false;
    field_.clear();
    for (;; c = get()) {
      if (c >= 0 && ++bytes > opt_.max_record_bytes) {
        problem(start_line_, fmt::format("a line of more than {} bytes", opt_.max_record_bytes),
                fmt::format("lines of at most {} bytes{}", opt_.max_record_bytes,
                            opt_.max_record_bytes == kMaxCsvLineBytes ? " (1 MiB)" : ""));
        return false;
      }
      if (quoted) {
        if (c < 0) {
          problem(start_line_, "a quoted field that does not end",
                  "a " + kind_ + " (RFC 4180: a quoted field ends with a quote)");
          return false;
        }
        if (c == '"') {
          if (peek() == '"')
            field_ += static_cast<char>(get());
          else
            quoted = false;
          continue;
        }
        if (c == '\n') ++line_;
        field_ += static_cast<char>(c);
        continue;
      }
      if (c == '\r' && peek() == '\n') continue;
      if (c < 0 || c == '\n' || c == ',') {
        fields.push_back(field_);
        field_.clear();
        if (c == ',') continue;
        if (c == '\n') ++line_;
        break;
      }
      if (c == '"' && trimmed(field_).empty()) {  // a quoted field (blanks before it dropped)
        quoted = was_quoted = true;
        field_.clear();
        continue;
      }
      field_ += static_cast<char>(c);
    }
    if (fields.size() == 1 && fields[0].empty() && !was_quoted) continue;  // a blank line
    if (++records_ > opt_.max_records) {
      problem(start_line_, fmt::format("more than {} data rows", opt_.max_records - 1),
              fmt::format("at most {} rows{}", opt_.max_records - 1,
                          opt_.max_records == kMaxCsvRows + 1 ? " (10^7)" : ""));
      return false;
    }
    return true;
  }
}

std::string_view trimmed(std::string_view text) {
  const auto a = text.find_first_not_of(" \t");
  if (a == std::string_view::npos) return {};
  const auto b = text.find_last_not_of(" \t");
  return text.substr(a, b - a + 1);
}

std::optional<double> csv_cell_number(std::string_view cell) {
  const std::string_view t = trimmed(cell);
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) return std::nullopt;
  return v;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// ---- numeric tables ----------------------------------------------------------------------

bool read_csv_rows(const std::filesystem::path& file, Diagnostics& diag,
                   const std::function<bool(const std::vector<std::string>&)>& on_header,
                   const std::function<bool(const std::vector<double>&, int)>& on_row) {
  CsvReader in(file, "CSV file", diag);
  std::vector<std::string> header, cells;
  if (!in.next(header)) {
    if (in.failed()) return false;
    diag.add({in.file_name(), "", in.line(), "no header line", "a header of column names"});
    return false;
  }
  for (auto& h : header) h = std::string(trimmed(h));
  if (!on_header(header)) return true;
  int problems = 0;
  constexpr int kMaxProblems = 20;
  std::vector<double> row;
  while (in.next(cells)) {
    const int ln = in.line();
    if (problems >= kMaxProblems) {
      diag.add({in.file_name(), "", ln, "more problems (the first 20 are shown)",
                "a file without them"});
      return true;
    }
    if (cells.size() != header.size()) {
      diag.add({in.file_name(), "", ln, std::to_string(cells.size()) + " values",
                std::to_string(header.size()) + " values, one per header column"});
      ++problems;
      continue;
    }
    row.assign(cells.size(), 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto v = csv_cell_number(cells[i]);
      if (!v || !std::isfinite(*v)) {
        diag.add({in.file_name(), header[i], ln, "'" + std::string(trimmed(cells[i])) + "'",
                  "a finite number"});
        ++problems;
        ok = false;
        continue;
      }
      row[i] = *v;
    }
    if (ok && !on_row(row, ln)) return true;
  }
  return !in.failed();
}

CsvTable read_csv(const std::filesystem::path& file, Diagnostics& diag) {
  CsvTable t;
  read_csv_rows(
      file, diag,
      [&](const std::vector<std::string>& header) {
        t.header = header;
        return true;
      },
      [&](const std::vector<double>& row, int line) {
        t.rows.push_back(row);
        t.row_lines.push_back(line);
        return true;
      });
  return t;
}

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)) {
  tmp_ = temp_beside(file_);
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + tmp_.string());
  // A writer that went back (rewind) ends where its stream position is now.
  const auto end = static_cast<std::uintmax_t>(out_.tellp());
  out_.close();
  if (std::filesystem::file_size(tmp_) != end) std::filesystem::resize_file(tmp_, end);
  std::filesystem::rename(tmp_, file_);
  committed_ = true;
}

void write_file_atomic(const std::filesystem::path& file, const std::string& text) {
  AtomicFile f(file);
  f.stream() << text;
  f.commit();
}

}  // namespace iwdsim::io
