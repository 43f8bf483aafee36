// Reading and writing the numeric CSV files of docs/model.md §6.3 and docs/interface.md (header
// line, then numbers).
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "io/diagnostics.hpp"

namespace iwdsim::io {

/// A numeric CSV table: named columns, rows of numbers, with the file line of each row.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;  ///< 1-based file line of each row
  /// Column index by name, −1 if absent.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV; unreadable files, ragged rows and non-numbers become diagnostics
/// (file, line, column, what was found).
CsvTable read_csv(const std::filesystem::path& file, Diagnostics& diag);

/// Streams a numeric CSV without holding it: a regular file only (io/input_file.hpp), lines of at
/// most kMaxCsvLineBytes, at most kMaxCsvRows data rows. `on_header` gets the column names (false:
/// stop), `on_row` each well-formed row of finite numbers with its 1-based line (false: stop).
/// Ragged rows and non-numbers become diagnostics; after 20 problems in the file the rest is not
/// read (one more line says so). Returns false when the file could not be read at all or a
/// limit was exceeded.
bool read_csv_rows(const std::filesystem::path& file, Diagnostics& diag,
                   const std::function<bool(const std::vector<std::string>&)>& on_header,
                   const std::function<bool(const std::vector<double>&, int)>& on_row);

/// Writes a file atomically: the content goes to `.file.iwdsim-tmp-PID` beside it, which is
/// renamed when complete (and removed when not: destructor).
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file);
  ~AtomicFile();  ///< removes the temporary file unless commit() was called
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  std::ofstream& stream() { return out_; }
  /// Flushes, closes and renames; throws std::runtime_error on I/O failure. A stream that was
  /// moved back (seekp) is cut at its position.
  void commit();

 private:
  std::filesystem::path file_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `file` atomically.
void write_file_atomic(const std::filesystem::path& file, const std::string& text);

}  // namespace iwdsim::io
