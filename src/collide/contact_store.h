// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The transient disc-disc contacts: candidate pairs from the cell grid,
// within the Verlet skin, sorted by (i, j), with their shear history and the
// linear law's coefficients fixed at the rebuild.
#pragma once

#include <vector>

#include "collide/cell_grid.h"

namespace debond {

struct ContactStore {
  std::vector<IndexPair> pair;
  std::vector<Real> shear;  ///< persistent shear force (unit: N)
  std::vector<Real> kn, ks, mu;
  std::size_t size() const { return pair.size(); }
};

}  // namespace debond
