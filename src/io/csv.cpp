// Numeric CSV reading and atomic file writing (docs/model.md §6.3, docs/interface.md).
#include "io/csv.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "io/input_file.hpp"
#include "io/result_dir.hpp"

namespace iwdsim::io {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r' && c != ' ' && c != '\t') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace

bool read_csv_rows(const std::filesystem::path& file, Diagnostics& diag,
                   const std::function<bool(const std::vector<std::string>&)>& on_header,
                   const std::function<bool(const std::vector<double>&, int)>& on_row) {
  const std::string name = file.string();
  if (auto p = input_file_problem(file, "CSV file", std::nullopt)) {
    diag.add(std::move(*p));
    return false;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    diag.add({name, "", 0, "no readable file", "a path to an existing CSV file"});
    return false;
  }
  // Lines are read into a bounded buffer: a file without line breaks must not fill the memory.
  std::vector<char> buf(kMaxCsvLineBytes + 2);
  int ln = 0;
  bool too_long = false;
  auto next_line = [&](std::string& line) {
    in.getline(buf.data(), static_cast<std::streamsize>(buf.size()));
    if (in.fail() && !in.eof() && in.gcount() == static_cast<std::streamsize>(buf.size()) - 1) {
      too_long = true;
      return false;
    }
    if (in.gcount() == 0 && !in) return false;
    ++ln;
    line.assign(buf.data());
    if (line.size() > kMaxCsvLineBytes) {
      --ln;
      too_long = true;
      return false;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  auto limit_line = [&] {
    diag.add({name, "", ln + 1, fmt::format("a line of more than {} bytes", kMaxCsvLineBytes),
              fmt::format("lines of at most {} bytes (1 MiB)", kMaxCsvLineBytes)});
    return false;
  };
  std::string line;
  std::vector<std::string> header;
  while (next_line(line)) {
    if (line.empty() || line[0] == '#') continue;
    header = split(line);
    break;
  }
  if (too_long) return limit_line();
  if (header.empty()) {
    diag.add({name, "", ln, "no header line", "a header of column names"});
    return false;
  }
  if (!on_header(header)) return true;
  std::size_t rows = 0;
  int problems = 0;
  constexpr int kMaxProblems = 20;
  std::vector<double> row;
  while (next_line(line)) {
    if (line.empty() || line[0] == '#') continue;
    if (++rows > kMaxCsvRows) {
      diag.add({name, "", ln, fmt::format("more than {} data rows", kMaxCsvRows),
                fmt::format("at most {} rows (10^7)", kMaxCsvRows)});
      return false;
    }
    if (problems >= kMaxProblems) {
      diag.add({name, "", ln, "more problems (the first 20 are shown)", "a file without them"});
      return true;
    }
    const auto cells = split(line);
    if (cells.size() != header.size()) {
      diag.add({name, "", ln, std::to_string(cells.size()) + " values",
                std::to_string(header.size()) + " values, one per header column"});
      ++problems;
      continue;
    }
    row.assign(cells.size(), 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      const auto r = std::from_chars(c.data(), c.data() + c.size(), row[i]);
      if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() ||
          !std::isfinite(row[i])) {
        diag.add({name, header[i], ln, "'" + c + "'", "a finite number"});
        ++problems;
        ok = false;
      }
    }
    if (ok && !on_row(row, ln)) return true;
  }
  if (too_long) return limit_line();
  return true;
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
