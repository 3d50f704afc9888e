// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Files that are either complete or absent, and run folders that are never
// reused. Every output writer of the io layer ends in writeFileAtomic: the
// content goes to `path.tmp` in the same folder, is fsync'ed, then renamed over
// `path` (rename is atomic within one file system), so a run killed mid-write
// leaves the previous version or nothing, never half a VTU or summary.json.
// makeRunDirectory creates the folder of a new run and never hands out one
// that already exists (docs/virtual-tests.md section 7: "never overwritten silently").
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace debond {

/// Write `content` to `path` atomically: `path.tmp` in the same folder, fsync,
/// rename over `path`, fsync of the folder. The parent folder must exist.
/// Throws std::runtime_error (with the path and errno text) on failure, and
/// std::invalid_argument for a path containing a NUL byte; no `.tmp` file is
/// left behind in either case.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

/// What makeRunDirectory does when `base` already exists.
enum class ExistingRunDir {
  AddSuffix,  ///< create base-2, base-3, ... (the first free one)
  Refuse,     ///< throw std::runtime_error, create nothing
};

/// Create a new, empty run folder and return its path. Parent folders of
/// `base` are created as needed. An existing folder (or file) is never
/// reused or touched: with ExistingRunDir::AddSuffix the first free name of
/// `base-2`, `base-3`, ... is taken (creation is race-free: each candidate is
/// claimed with one mkdir). Throws std::runtime_error on refusal or failure,
/// std::invalid_argument for a path containing a NUL byte (nothing created).
std::filesystem::path makeRunDirectory(const std::filesystem::path& base,
                                       ExistingRunDir ifExists = ExistingRunDir::AddSuffix);

/// Read a whole file into a string. Throws std::runtime_error if it cannot.
std::string readFile(const std::filesystem::path& path);

}  // namespace debond
