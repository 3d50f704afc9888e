// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// History CSV: the header, exact round trip of doubles, and resume (truncate
// to the checkpoint's rows, then append) reproducing an uninterrupted file
// byte for byte.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io_test_dir.h"

namespace debond {
namespace {

const std::vector<std::string> kColumns = {"time_s", "disp_m", "force_x_N"};

// A row of awkward doubles for step k.
std::vector<double> rowAt(int k) {
  return {k * 1e-9 / 3.0, std::sqrt(2.0) * 1e-6 * k, -std::exp(k * 0.37) * 1e3};
}

void writeRows(CsvWriter& w, int from, int to) {
  for (int k = from; k < to; ++k) w.writeRow(rowAt(k));
}

TEST(IoCsvWriter, HeaderAndRowsParseBackExactly) {
  const test::ScratchDir dir;
  const auto path = dir / "history.csv";
  {
    CsvWriter w = CsvWriter::create(path, kColumns);
    writeRows(w, 0, 20);
    w.writeRow(
        {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(), 0.1});
    EXPECT_EQ(w.rowCount(), 21);
  }
  std::istringstream in(readFile(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,disp_m,force_x_N");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      double v = 0;
      const auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      EXPECT_EQ(res.ec, std::errc()) << cell;
      row.push_back(v);
    }
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 21u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(rows[k], rowAt(k)) << "row " << k;
  EXPECT_EQ(rows[20][0], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(rows[20][1], std::numeric_limits<double>::max());
  EXPECT_EQ(CsvWriter::countRows(path), 21);
}

TEST(IoCsvWriter, ResumeAfterTruncateIsByteIdentical) {
  const test::ScratchDir dir;
  {
    CsvWriter w = CsvWriter::create(dir / "full.csv", kColumns, 1);
    writeRows(w, 0, 50);
  }
  // The interrupted run wrote 37 rows and half a line; its checkpoint is at 30.
  {
    CsvWriter w = CsvWriter::create(dir / "resumed.csv", kColumns);
    writeRows(w, 0, 37);
  }
  std::ofstream(dir / "resumed.csv", std::ios::app) << "1.5e-0";
  {
    CsvWriter w = CsvWriter::resume(dir / "resumed.csv", kColumns, 30);
    EXPECT_EQ(w.rowCount(), 30);
    writeRows(w, 30, 50);
  }
  EXPECT_EQ(readFile(dir / "resumed.csv"), readFile(dir / "full.csv"));
}

TEST(IoCsvWriter, TruncateCountsOnlyCompleteRows) {
  const test::ScratchDir dir;
  const auto path = dir / "h.csv";
  {
    CsvWriter w = CsvWriter::create(path, kColumns);
    writeRows(w, 0, 3);
  }
  std::ofstream(path, std::ios::app) << "7,8";  // partial 4th row
  EXPECT_THROW(CsvWriter::truncateRows(path, 4), std::runtime_error);
  CsvWriter::truncateRows(path, 3);
  EXPECT_EQ(CsvWriter::countRows(path), 3);
  CsvWriter::truncateRows(path, 0);
  EXPECT_EQ(readFile(path), "time_s,disp_m,force_x_N\n");
}

TEST(IoCsvWriter, RejectsBadInput) {
  const test::ScratchDir dir;
  EXPECT_THROW(CsvWriter::create(dir / "a.csv", {"time_s", "bad,name"}), std::runtime_error);
  {
    CsvWriter w = CsvWriter::create(dir / "b.csv", kColumns);
    EXPECT_THROW(w.writeRow({1.0, 2.0}), std::invalid_argument);
  }
  EXPECT_THROW(CsvWriter::resume(dir / "b.csv", {"time_s", "disp_m"}, 0), std::runtime_error);
}

TEST(IoCsvWriter, FlushEveryRowMakesRowsVisible) {
  const test::ScratchDir dir;
  CsvWriter w = CsvWriter::create(dir / "f.csv", kColumns, 1);
  writeRows(w, 0, 2);
  EXPECT_EQ(CsvWriter::countRows(dir / "f.csv"), 2);  // still open
}

}  // namespace
}  // namespace debond
