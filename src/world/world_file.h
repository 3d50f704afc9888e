// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The world file: a saved specimen or a checkpoint, in one versioned binary
// format (docs/file-format.md). It holds everything the step depends on —
// particles, groups, contact laws, walls, bonds with their state, contacts
// with their shear history, the energy ledger, time and the neighbour-list
// bookkeeping — so that a loaded world continues bit for bit as the saved
// one would have. A truncated file, a file of another format version or a
// file whose checksum does not match is refused with a message; loading
// never crashes on bad bytes.
#pragma once

#include <filesystem>
#include <string>

#include "world/world.h"
#include "world/world3.h"

namespace debond {

/// Format version written by this build; files of any other version are refused.
inline constexpr std::uint32_t kWorldFileVersion = 3;

/// Opaque extra state of a caller (e.g. the run driver's counters), stored
/// verbatim after the world.
using WorldFileExtra = std::string;

/// Serialise the world (and `extra`) to bytes. A 3D world has a signature of
/// its own: each dimension's reader refuses the other's files by name.
std::string encodeWorld(const World& w, const WorldFileExtra& extra = {});
std::string encodeWorld(const World3& w, const WorldFileExtra& extra = {});

/// Parse bytes into a world. Returns an empty string on success, else a
/// message saying what is wrong (`source` names the file in it).
std::string decodeWorld(const std::string& bytes, const std::string& source, World& w,
                        WorldFileExtra* extra = nullptr);
std::string decodeWorld(const std::string& bytes, const std::string& source, World3& w,
                        WorldFileExtra* extra = nullptr);

/// Write atomically (temporary file, then rename). Throws a std::exception
/// naming the file when it cannot be written (a full disk included).
void saveWorld(const std::filesystem::path& path, const World& w, const WorldFileExtra& extra = {});
void saveWorld(const std::filesystem::path& path, const World3& w,
               const WorldFileExtra& extra = {});

/// Read a world file; an empty string on success, else the error message.
std::string loadWorld(const std::filesystem::path& path, World& w, WorldFileExtra* extra = nullptr);
std::string loadWorld(const std::filesystem::path& path, World3& w,
                      WorldFileExtra* extra = nullptr);

}  // namespace debond
