// SPDX-License-Identifier: MIT
// CSV reading with errors that name the file, the line and the column.
//
// Why it exists: runs, recordings and tracker logs are CSV files that people and cameras write,
// and a reader that returns 0 for a missing or garbled cell hides the problem. CsvReader reads
// one row at a time (bounded memory: lines longer than max_line_bytes are an error, not an
// allocation), maps required column names to indices once, and converts cells with strict
// parsing: "nan", "inf", empty cells and trailing garbage are errors unless allowed.
//
// Prefer CsvReader::require() at start-up for every column you need, so that a file with a
// missing column fails before any work is done.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gs {

class CsvReader {
 public:
  /// Opens `path` and reads the header line. Lines starting with '#' are comments and skipped
  /// anywhere in the file. Throws gs::Error when the file cannot be opened or has no header.
  explicit CsvReader(const std::string& path, std::size_t max_line_bytes = 1 << 20);

  /// With true, a last data line without its line feed is an error ("cut off: the file is
  /// truncated") instead of a row: for files that writers always end with '\n' (recordings).
  void require_final_newline(bool on) { require_lf_ = on; }

  /// Index of a column, or throws gs::Error "FILE:1: missing column 'NAME'".
  int require(std::string_view name) const;
  /// Index of a column, or -1.
  int find(std::string_view name) const;
  const std::vector<std::string>& header() const { return header_; }

  /// Reads the next data row; false at end of file. Throws on over-long lines and on rows
  /// whose number of cells differs from the header's.
  bool next();
  /// 1-based line number of the current row in the file.
  long line() const { return line_; }
  const std::string& path() const { return path_; }

  std::string_view cell(int col) const { return cells_[static_cast<std::size_t>(col)]; }
  /// Strict conversions; the error names file, line and column.
  double number(int col) const;                          // finite double
  std::int64_t integer(int col) const;                   // decimal integer
  std::optional<double> optional_number(int col) const;  // empty cell -> nullopt

 private:
  [[noreturn]] void fail(int col, const std::string& msg) const;
  bool read_line(std::string& out);
  void split(const std::string& s);

  std::string path_;
  std::ifstream in_;
  std::size_t max_line_;
  std::vector<std::string> header_;
  std::string buf_;
  std::vector<std::string_view> cells_;
  long line_ = 0;
  bool last_had_lf_ = true, require_lf_ = false;
};

/// Strictly parses a finite double; returns false on garbage, NaN or infinity.
bool parse_double(std::string_view s, double& out);
/// Strictly parses a decimal integer.
bool parse_int(std::string_view s, std::int64_t& out);

}  // namespace gs
