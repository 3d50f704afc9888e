// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The run driver's small formatting: lengths in nm, um or mm by magnitude,
// and an ETA that is not shown before it can be estimated.
#include <gtest/gtest.h>

#include "io/progress.h"

namespace debond {
namespace {

TEST(RunFormatting, LengthsTakeTheUnitOfTheirMagnitude) {
  EXPECT_EQ(formatLength(0), "0 um");
  EXPECT_EQ(formatLength(12.34e-9), "12.3 nm");
  EXPECT_EQ(formatLength(0.5e-9), "0.50 nm");
  EXPECT_EQ(formatLength(4.567e-6), "4.57 um");
  EXPECT_EQ(formatLength(-4.567e-6), "-4.57 um");
  EXPECT_EQ(formatLength(250e-6), "250 um");
  EXPECT_EQ(formatLength(999.97e-6), "1.00 mm");  // not "1000 um"
  EXPECT_EQ(formatLength(1.2e-3), "1.20 mm");
  EXPECT_EQ(formatLength(2.5), "2.50 m");
}

TEST(RunFormatting, SecondsKeepATenthBelowAMinute) {
  EXPECT_EQ(Progress::formatSeconds(0.04), "0.0s");
  EXPECT_EQ(Progress::formatSeconds(3.26), "3.3s");
  EXPECT_EQ(Progress::formatSeconds(125), "2m05s");
  EXPECT_EQ(Progress::formatSeconds(7300), "2h01m");
}

TEST(RunFormatting, NoEtaBeforeOnePercentAndTwoSeconds) {
  EtaEstimator eta;
  // The first call (a first step taken in a millisecond) gives no ETA,
  // however little is done: the old bar read 260 h here.
  EXPECT_FALSE(eta.update(0.001, 1e-8));
  EXPECT_FALSE(eta.update(1.0, 0.2));     // 20 % done, but only 1 s
  EXPECT_FALSE(eta.update(30.0, 0.005));  // 30 s, but under 1 % done since the first call
  // 10 % done in 5 s after the first call: 90 % more take 45 s at that rate.
  EtaEstimator steady;
  ASSERT_FALSE(steady.update(0, 0));
  const auto e = steady.update(5, 0.1);
  ASSERT_TRUE(e);
  EXPECT_DOUBLE_EQ(*e, 45);
  EXPECT_DOUBLE_EQ(*steady.update(10, 0.5), 10);  // mean rate since the first call
  EXPECT_DOUBLE_EQ(*steady.update(20, 1.0), 0);
  // A resumed run starts counting at its own first call.
  EtaEstimator resumed;
  ASSERT_FALSE(resumed.update(100, 0.6));
  EXPECT_DOUBLE_EQ(*resumed.update(104, 0.7), 12);
}

}  // namespace
}  // namespace debond
