// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// CsvWriter: stdio with a reused row buffer, std::to_chars for numbers, and
// truncation by byte offset of the n-th line end for resume.
#include "io/csv_writer.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.h"

namespace debond {
namespace {

std::string joinHeader(const std::vector<std::string>& columns) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c];
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::runtime_error("bad CSV column name '" + name + "'");
    }
    if (c > 0) header += ',';
    header += name;
  }
  if (columns.empty()) throw std::runtime_error("CSV needs at least one column");
  return header + '\n';
}

// Byte offset just after the `lines`-th '\n' of `text`, or npos if fewer.
std::size_t endOfLine(const std::string& text, std::int64_t lines) {
  std::size_t at = 0;
  for (std::int64_t k = 0; k < lines; ++k) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) return std::string::npos;
    at = nl + 1;
  }
  return at;
}

}  // namespace

void appendNumber(std::string& out, double value) {
  char buf[32];  // shortest double is at most 24 characters
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

CsvWriter CsvWriter::create(const std::filesystem::path& path, std::vector<std::string> columns,
                            int flushEveryRows) {
  const std::string header = joinHeader(columns);
  if (path.native().find('\0') != std::string::npos)
    throw std::invalid_argument("CSV path contains a NUL byte");
  CsvWriter w;
  w.m_path = path;
  w.m_columns = std::move(columns);
  w.m_flushEveryRows = flushEveryRows;
  w.m_file.reset(std::fopen(path.c_str(), "wb"));
  if (!w.m_file) throw std::runtime_error("cannot create CSV '" + path.string() + "'");
  if (std::fwrite(header.data(), 1, header.size(), w.m_file.get()) != header.size()) {
    throw std::runtime_error("cannot write CSV '" + path.string() + "'");
  }
  w.flush();
  return w;
}

CsvWriter CsvWriter::resume(const std::filesystem::path& path, std::vector<std::string> columns,
                            std::int64_t keepRows, int flushEveryRows) {
  const std::string header = joinHeader(columns);
  const std::string text = readFile(path);
  if (text.compare(0, header.size(), header) != 0) {
    throw std::runtime_error("CSV '" + path.string() + "' has a different header; cannot resume");
  }
  truncateRows(path, keepRows);
  CsvWriter w;
  w.m_path = path;
  w.m_columns = std::move(columns);
  w.m_flushEveryRows = flushEveryRows;
  w.m_rowCount = keepRows;
  w.m_file.reset(std::fopen(path.c_str(), "ab"));
  if (!w.m_file) throw std::runtime_error("cannot append to CSV '" + path.string() + "'");
  return w;
}

void CsvWriter::truncateRows(const std::filesystem::path& path, std::int64_t keepRows) {
  if (keepRows < 0) throw std::runtime_error("truncateRows: negative row count");
  const std::string text = readFile(path);
  const std::size_t cut = endOfLine(text, keepRows + 1);  // +1: the header line
  if (cut == std::string::npos) {
    throw std::runtime_error("CSV '" + path.string() + "' has fewer than " +
                             std::to_string(keepRows) + " complete rows; cannot resume");
  }
  std::filesystem::resize_file(path, cut);
}

std::int64_t CsvWriter::countRows(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  std::int64_t lines = 0;
  for (const char c : text) lines += (c == '\n');
  return lines > 0 ? lines - 1 : 0;
}

void CsvWriter::writeRow(std::span<const double> values) {
  if (!m_file) throw std::runtime_error("CSV '" + m_path.string() + "' is closed");
  if (values.size() != m_columns.size()) {
    throw std::invalid_argument("CSV row has " + std::to_string(values.size()) + " values for " +
                                std::to_string(m_columns.size()) + " columns");
  }
  m_row.clear();
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c > 0) m_row += ',';
    appendNumber(m_row, values[c]);
  }
  m_row += '\n';
  if (std::fwrite(m_row.data(), 1, m_row.size(), m_file.get()) != m_row.size()) {
    throw std::runtime_error("cannot write CSV '" + m_path.string() + "'");
  }
  ++m_rowCount;
  if (m_flushEveryRows > 0 && ++m_sinceFlush >= m_flushEveryRows) flush();
}

void CsvWriter::flush() {
  m_sinceFlush = 0;
  if (m_file && std::fflush(m_file.get()) != 0) {
    throw std::runtime_error("cannot flush CSV '" + m_path.string() + "'");
  }
}

void CsvWriter::close() {
  if (!m_file) return;
  flush();
  m_file.reset();
}

}  // namespace debond
