// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// summary.json round trip: fixed fields, exact doubles, NaN as null.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/json_summary.h"
#include "io_test_dir.h"

namespace debond {
namespace {

TEST(IoJsonSummary, RoundTripKeepsFieldsAndDoubles) {
  const test::ScratchDir dir;
  nlohmann::json doc = makeSummary("microbond_vertical_7deg");
  doc["results"]["peak_force_N"] = 0.1 + 0.2;
  doc["results"]["bad"] = std::nan("");
  doc["performance"]["particle_steps_per_s"] = 1.5e7;
  writeJsonFile(dir / "summary.json", doc);
  EXPECT_EQ(test::countTmpFiles(dir.path()), 0);

  const nlohmann::json back = readJsonFile(dir / "summary.json");
  EXPECT_EQ(back["scenario"], "microbond_vertical_7deg");
  EXPECT_EQ(back["code"]["name"], "debond");
  EXPECT_FALSE(back["code"]["version"].get<std::string>().empty());
  EXPECT_EQ(back["results"]["peak_force_N"].get<double>(), 0.1 + 0.2);
  EXPECT_TRUE(back["results"]["bad"].is_null());
}

TEST(IoJsonSummary, ParseErrorNamesTheFile) {
  const test::ScratchDir dir;
  std::ofstream(dir / "broken.json") << "{\"a\": ";
  try {
    readJsonFile(dir / "broken.json");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace debond
