// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A World as the plain particle and bond lists of specimen/specimen_csv.h
// (docs/exchange.md): what `debond export` writes and kind = "csv" reads.
#pragma once

#include <vector>

#include "specimen/specimen_csv.h"
#include "world/world.h"
#include "world/world3.h"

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

struct SpecimenRows3 {
  std::vector<CsvParticle3> particles;  ///< in tag order
  std::vector<CsvBond> bonds;           ///< by model, then in each store's order
};

/// The same for a sphere world: every sphere (density m / (4/3 pi r^3) /
/// `densityScale`) and every bond with its particles' tags, kind, model and
/// state, and the coefficients of the models that share the 2D columns
/// (contact and softening bonds); the 3D parallel bond's (with its twist and
/// bending terms) are left empty.
SpecimenRows3 specimenRows(const World3& w, Real densityScale = 1);

}  // namespace debond
