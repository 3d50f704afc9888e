// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The history CSV of a run (docs/virtual-tests.md section 7): one header line of column
// names that carry their SI unit (`time_s,disp_m,force_x_N`), then one row of
// doubles per record. Numbers are written with std::to_chars' shortest
// round-trip form, so parsing a row gives back the exact doubles and the bytes
// depend only on the values (no locale, no printf rounding). A resumed run
// truncates the file to the rows of its checkpoint and appends; because the
// formatting is a pure function of the values, the result is byte-identical
// to an uninterrupted run. The file is appended to in place, not written
// atomically: it grows for the whole run and is checked by row count instead.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace debond {

/// Append one double to `out` in shortest round-trip form ("0.1", "1e-06",
/// "nan", "inf", "-inf"). Shared by the CSV and VTU writers.
void appendNumber(std::string& out, double value);

/// Writer of one history CSV. Move-only; the file closes (and flushes) when the
/// writer is destroyed.
class CsvWriter {
 public:
  /// Create `path` (replacing any old file) and write the header. Column names
  /// must be non-empty and free of commas, quotes and line breaks.
  /// `flushEveryRows` = 0 flushes only on flush() and close; 1 after every row.
  /// Throws std::runtime_error on bad names or I/O failure.
  static CsvWriter create(const std::filesystem::path& path, std::vector<std::string> columns,
                          int flushEveryRows = 0);

  /// Reopen the CSV of an interrupted run: check that its header is `columns`,
  /// keep its first `keepRows` data rows (truncateRows) and append after them.
  /// Throws std::runtime_error if the header differs or rows are missing.
  static CsvWriter resume(const std::filesystem::path& path, std::vector<std::string> columns,
                          std::int64_t keepRows, int flushEveryRows = 0);

  /// Cut the file to its header plus the first `keepRows` complete data rows.
  /// A partial last line (a crash mid-write) counts as no row. Throws
  /// std::runtime_error if the file has fewer than `keepRows` complete rows.
  static void truncateRows(const std::filesystem::path& path, std::int64_t keepRows);

  /// Number of complete data rows of a CSV file (lines after the header).
  static std::int64_t countRows(const std::filesystem::path& path);

  CsvWriter(CsvWriter&&) noexcept = default;
  CsvWriter& operator=(CsvWriter&&) noexcept = default;
  ~CsvWriter() = default;

  /// Write one row; `values.size()` must equal the column count (throws
  /// std::invalid_argument otherwise). No allocation once the row buffer has
  /// grown to its working size.
  void writeRow(std::span<const double> values);
  /// Convenience overload: `writer.writeRow({t, u, f})`.
  void writeRow(std::initializer_list<double> values) {
    writeRow(std::span<const double>(values.begin(), values.size()));
  }

  /// Push buffered rows to the operating system (not fsync).
  void flush();
  /// Flush and close; further writes throw. Called by the destructor.
  void close();

  const std::vector<std::string>& columns() const { return m_columns; }
  /// Data rows in the file so far (kept rows of a resume included).
  std::int64_t rowCount() const { return m_rowCount; }
  const std::filesystem::path& path() const { return m_path; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  CsvWriter() = default;

  std::filesystem::path m_path;
  std::unique_ptr<std::FILE, FileCloser> m_file;
  std::vector<std::string> m_columns;
  std::string m_row;  ///< reused row buffer
  std::int64_t m_rowCount = 0;
  int m_flushEveryRows = 0;
  int m_sinceFlush = 0;
};

}  // namespace debond
