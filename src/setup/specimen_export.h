// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A World as the plain particle and bond lists of specimen/specimen_csv.h
// (docs/exchange.md): what `debond export` writes and kind = "csv" reads.
#pragma once

#include <vector>

#include "specimen/specimen_csv.h"
#include "world/world.h"

namespace debond {

struct SpecimenRows {
  std::vector<CsvParticle> particles;  ///< in tag order
  std::vector<CsvBond> bonds;          ///< by model, then in each store's order
};

/// Every particle (position, radius, group, tag, velocity, spin, and the
/// density of its disc: its mass / (pi r^2 t) / `densityScale`, so that a
/// run's density scaling does not leak into the exported material) and every
/// bond (its particles' tags, kind label, model, state and coefficients in
/// force units, setup/bond_columns.h), broken ones included.
SpecimenRows specimenRows(const World& w, Real densityScale = 1);

}  // namespace debond
