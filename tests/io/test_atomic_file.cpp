// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Atomic writes leave the complete file and no temporary behind; run folders
// are never reused: an existing one gets a -2, -3, ... sibling or a refusal.
#include <gtest/gtest.h>

#include <fstream>

#include "io/atomic_file.h"
#include "io_test_dir.h"

namespace debond {
namespace {

TEST(IoAtomicFile, WritesContentAndLeavesNoTmp) {
  const test::ScratchDir dir;
  const auto path = dir / "a.txt";
  writeFileAtomic(path, "first version\n");
  writeFileAtomic(path, "second\n");
  EXPECT_EQ(readFile(path), "second\n");
  EXPECT_EQ(test::countTmpFiles(dir.path()), 0);
}

TEST(IoAtomicFile, FailureThrowsAndLeavesNoTmp) {
  const test::ScratchDir dir;
  // The target is a folder: the rename fails, the temporary must go away.
  std::filesystem::create_directory(dir / "taken");
  EXPECT_THROW(writeFileAtomic(dir / "taken", "x"), std::runtime_error);
  EXPECT_EQ(test::countTmpFiles(dir.path()), 0);
  EXPECT_THROW(writeFileAtomic(dir / "missing" / "a.txt", "x"), std::runtime_error);
}

TEST(IoAtomicFile, PathsWithANulByteAreRefusedAndNothingIsCreated) {
  const test::ScratchDir dir;
  // Cut at the NUL, the name would be "out": a silent write elsewhere.
  const std::filesystem::path bad = dir / std::string("out\0side", 8);
  EXPECT_THROW(makeRunDirectory(bad, ExistingRunDir::Refuse), std::invalid_argument);
  EXPECT_THROW(makeRunDirectory(bad, ExistingRunDir::AddSuffix), std::invalid_argument);
  EXPECT_THROW(writeFileAtomic(bad, "x"), std::invalid_argument);
  EXPECT_THROW(readFile(bad), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.tmp"));
}

TEST(IoRunDirectory, NewFolderIsCreatedWithParents) {
  const test::ScratchDir dir;
  const auto made = makeRunDirectory(dir / "runs" / "dcb");
  EXPECT_EQ(made, dir / "runs" / "dcb");
  EXPECT_TRUE(std::filesystem::is_directory(made));
}

TEST(IoRunDirectory, ExistingFolderIsNeverReused) {
  const test::ScratchDir dir;
  const auto base = dir / "microbond";
  const auto first = makeRunDirectory(base);
  std::ofstream(first / "history.csv") << "time_s\n1\n";
  // A file (not a folder) named like the next candidate is skipped too.
  std::ofstream(dir / "microbond-2") << "x";
  const auto second = makeRunDirectory(base);
  const auto third = makeRunDirectory(dir.path().string() + "/microbond/");  // trailing slash
  EXPECT_EQ(second, dir / "microbond-3");
  EXPECT_EQ(third, dir / "microbond-4");
  EXPECT_EQ(readFile(first / "history.csv"), "time_s\n1\n");
  EXPECT_TRUE(std::filesystem::is_empty(second));
}

TEST(IoRunDirectory, RefuseLeavesExistingFolderAlone) {
  const test::ScratchDir dir;
  const auto base = makeRunDirectory(dir / "epoxy");
  std::ofstream(base / "keep.txt") << "data";
  EXPECT_THROW(makeRunDirectory(base, ExistingRunDir::Refuse), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "epoxy-2"));
  EXPECT_EQ(readFile(base / "keep.txt"), "data");
}

}  // namespace
}  // namespace debond
