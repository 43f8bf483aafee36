// Numeric CSV reading and atomic file writing (docs/model.md §6.3, docs/interface.md).
#include "io/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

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

CsvTable read_csv(const std::filesystem::path& file, Diagnostics& diag) {
  CsvTable t;
  std::ifstream in(file);
  if (!in) {
    diag.add({file.string(), "", 0, "no readable file", "a path to an existing CSV file"});
    return t;
  }
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line[0] == '#') continue;
    t.header = split(line);
    break;
  }
  if (t.header.empty()) {
    diag.add({file.string(), "", ln, "no header line", "a header of column names"});
    return t;
  }
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty() || line == "\r" || line[0] == '#') continue;
    const auto cells = split(line);
    if (cells.size() != t.header.size()) {
      diag.add({file.string(), "", ln, std::to_string(cells.size()) + " values",
                std::to_string(t.header.size()) + " values, one per header column"});
      continue;
    }
    std::vector<double> row(cells.size());
    bool ok = true;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& c = cells[i];
      const auto r = std::from_chars(c.data(), c.data() + c.size(), row[i]);
      if (c.empty() || r.ec != std::errc() || r.ptr != c.data() + c.size() ||
          !std::isfinite(row[i])) {
        diag.add({file.string(), t.header[i], ln, "'" + c + "'", "a finite number"});
        ok = false;
      }
    }
    if (ok) {
      t.rows.push_back(std::move(row));
      t.row_lines.push_back(ln);
    }
  }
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
