// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Reordering of the particle arrays (used for cache-friendly sorting).
#include "particles/particle_store.h"

#include "core/permute.h"

namespace debond {

void ParticleStore::permute(std::span<const std::uint32_t> perm) {
  applyPermutation(pos, perm);
  applyPermutation(vel, perm);
  applyPermutation(spin, perm);
  applyPermutation(angle, perm);
  applyPermutation(force, perm);
  applyPermutation(moment, perm);
  applyPermutation(radius, perm);
  applyPermutation(mass, perm);
  applyPermutation(inertia, perm);
  applyPermutation(invMass, perm);
  applyPermutation(invInertia, perm);
  applyPermutation(fixity, perm);
  applyPermutation(fixedVel, perm);
  applyPermutation(fixedSpin, perm);
  applyPermutation(appliedForce, perm);
  applyPermutation(appliedMoment, perm);
  applyPermutation(group, perm);
  applyPermutation(tag, perm);
  for (std::size_t k = 0; k < tag.size(); ++k) tagToIndex[tag[k]] = static_cast<std::uint32_t>(k);
}

}  // namespace debond
