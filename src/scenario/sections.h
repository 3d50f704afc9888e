// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the parser: the readers of the scenario's sections, one per
// table of docs/scenarios.md, each filling its part of ScenarioDef and
// reporting problems through a TableReader. parse.cpp calls them in a fixed
// order (materials before groups, groups before bond rules and boundaries)
// so that names can be checked against what is defined.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenario/reader.h"
#include "scenario/scenario_def.h"

namespace debond {

/// A region from an inline table at `key` of `r` (docs/scenarios.md, "Regions").
bool readRegion(TableReader& r, std::string_view key, RegionDef& out, Need need);
/// The same in a 3D scenario (world.dimension = 3): the 3D shapes.
bool readRegion3(TableReader& r, std::string_view key, Region3Def& out, Need need);
/// A direction at `key` (required, 3 numbers), normalised; a zero vector is an error.
bool readUnitNormal(TableReader& r, std::string_view key, Vec3& out);

/// Calls `fn(table, path)` for every entry of the array of tables at `key`;
/// reports entries that are not tables and a plain table given instead of [[key]].
void forEachEntry(TableReader& r, std::string_view key,
                  const std::function<void(const toml::table&, const std::string&)>& fn);

/// "file:line" of a node, for "already defined at ..." messages.
std::string positionOf(const toml::node& n);

/// A list of names for checkNames that accepts every name: the group names
/// of a saved specimen, which only set-up can check (it reads the file).
const std::vector<std::string>& namesOfTheSpecimenFile();

/// Checks that every name in `names` (at r's key `key`) is one of `defined`
/// ("*" allowed when `wildcard`); reports the others with a suggestion.
bool checkNames(TableReader& r, std::string_view key, const std::vector<std::string>& names,
                const std::vector<std::string>& defined, std::string_view what, bool wildcard);

/// [bonds]: gap_tolerance and the [[bonds.rule]] entries.
void readBonds(TableReader& r, const std::vector<std::string>& groups, ScenarioDef& s);
/// [[boundary]], [[wall]] and [blade].
void readBoundaries(TableReader& r, const std::vector<std::string>& groups, ScenarioDef& s);
void readWalls(TableReader& r, ScenarioDef& s);
void readBlade(TableReader& r, BladeDef& b);
/// [microbond] of a 3D scenario with type = "microbond" (also when the table
/// is absent: every key at its default). `materials`: the names defined.
void readMicrobond3(TableReader& r, const std::vector<std::string>& materials, MicrobondDef& m);
/// [loading]: which wall or boundary is measured (after walls, boundaries and blade).
void readLoading(TableReader& r, ScenarioDef& s);

}  // namespace debond
