// Reading and writing CSV files (docs/model.md §6.3, docs/interface.md): the one CSV reader of
// iwdsim (RFC 4180 records, the limits of io/input_file.hpp), the numeric tables on top of it,
// the quoting of a written field, and atomic file writing (docs/architecture.md, "The formats
// kit").
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/input_file.hpp"

namespace iwdsim::io {

/// Streams the records of a CSV file, one at a time (RFC 4180: a field in double quotes may
/// hold commas, doubled quotes and line breaks; CRLF or LF line ends). The file must be a
/// regular file, opened without blocking (io/input_file.hpp); a UTF-8 byte-order mark at its
/// start is skipped; blank lines are skipped, and with `comments` so are lines starting with
/// '#'. A record is at most `max_record_bytes` long and there are at most `max_records` of them
/// (the header counts as one). Every problem is recorded in `diag` as one located line, after
/// which next() returns false and failed() is true.
class CsvReader {
 public:
  struct Options {
    bool comments = true;
    std::size_t max_records = kMaxCsvRows + 1;
    std::size_t max_record_bytes = kMaxCsvLineBytes;
  };
  /// `kind` names what the file must be ("CSV file", "timeseries.csv written by iwdsim run").
  CsvReader(const std::filesystem::path& file, std::string kind, Diagnostics& diag);
  CsvReader(const std::filesystem::path& file, std::string kind, Diagnostics& diag,
            Options options);
  ~CsvReader();
  CsvReader(const CsvReader&) = delete;
  CsvReader& operator=(const CsvReader&) = delete;

  /// The next record's fields (as they are: no blanks removed); false at the end or on a
  /// problem.
  bool next(std::vector<std::string>& fields);
  /// The 1-based line the last record started on.
  int line() const { return start_line_; }
  /// Whether the file could not be opened or a problem stopped the reading.
  bool failed() const { return failed_; }
  const std::string& file_name() const { return name_; }

 private:
  int get();   ///< the next byte, −1 at the end or on a read error
  int peek();  ///< the next byte without taking it
  bool fill();
  void problem(int line, std::string found, std::string allowed);

  std::string name_, kind_;
  Diagnostics& diag_;
  Options opt_;
  int fd_ = -1;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
  bool started_ = false, failed_ = false, at_end_ = false;
  int line_ = 1, start_line_ = 0;
  std::size_t records_ = 0;
  std::string field_;
};

/// `text` without the spaces and tabs at its ends.
std::string_view trimmed(std::string_view text);

/// A number of a CSV cell: the whole cell (blanks at its ends aside) must be a number, as
/// std::from_chars reads it ("1 0", "1,5", "12abc" and "" are not). nullopt when it is not.
std::optional<double> csv_cell_number(std::string_view cell);

/// A CSV field as written: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view text);

/// A numeric CSV table: named columns, rows of numbers, with the file line of each row.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;  ///< 1-based file line of each row
  /// Column index by name, −1 if absent.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV (read_csv_rows); unreadable files, ragged rows and non-numbers become
/// diagnostics (file, line, column, what was found).
CsvTable read_csv(const std::filesystem::path& file, Diagnostics& diag);

/// Streams a numeric CSV without holding it (CsvReader, with '#' comment lines): lines of at
/// most kMaxCsvLineBytes, at most kMaxCsvRows data rows. `on_header` gets the column names, each
/// without the blanks at its ends (false: stop), `on_row` each well-formed row of finite numbers
/// (csv_cell_number) with its 1-based line (false: stop).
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
