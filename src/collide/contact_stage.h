// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The two stages of the disc-disc contacts: the rebuild of the candidate
// list (keeping each pair's shear history) and the linear contact law over
// the candidates in a step.
#pragma once

#include <span>
#include <vector>

#include "collide/cell_grid.h"
#include "collide/contact_store.h"
#include "forces/force_target.h"
#include "laws/linear_slip.h"
#include "particles/particle_store.h"

namespace debond {

/// The contact laws by group pair: law(a, b) = laws[a * groups + b].
struct ContactLawTable {
  std::span<const LinearContactParams> laws;
  std::size_t groups = 0;
  const LinearContactParams& operator()(std::int32_t a, std::int32_t b) const {
    return laws[std::size_t(a) * groups + std::size_t(b)];
  }
};

/// Rebuild the candidates: the pairs within `skin` of touching, except the
/// excluded ones, found by `grid`, carrying the shear history over by merging
/// the old and new (i, j)-sorted lists. A pair that appears already
/// overlapping (a bond that just broke under compression) adds its spring
/// energy to `contactFormation` (unit: J).
void rebuildContacts(ContactStore& contacts, CellGrid& grid, const ParticleStore& P,
                     const ExclusionList& exclude, const ContactLawTable& law, Real thickness,
                     Real skin, Real& contactFormation);

/// The linear contacts of one step into `target`; returns the friction work
/// of the step (unit: J). `scratch` holds the blocks' partial sums.
Real evaluateContacts(ContactStore& contacts, const ForceTarget& target, Real dt,
                      std::vector<Real>& scratch);

}  // namespace debond
