// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// ParticleStoreT<D>: every particle of a simulation as structure-of-arrays,
// discs for Dim2 (ParticleStore) and spheres for Dim3 (ParticleStore3). Loops
// take the arrays they need; nothing here knows about contacts or bonds.
// Identity is the tag (stable for the life of a particle); the array index may
// change when particles are re-sorted for cache locality, and `indexOf` maps
// a tag back to its current index.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/assert.h"
#include "core/dim.h"
#include "core/permute.h"

namespace debond {

/// Bits of ParticleStore::fixity: a fixed component keeps its prescribed
/// value. In 2D the spin is about z (kFixSpin); a 3D particle also has vz and
/// the spins about x and y, whose bits follow the 2D ones, so that a fixity
/// byte means the same in both.
enum FixBits : std::uint8_t {
  kFixVx = 1u << 0,
  kFixVy = 1u << 1,
  kFixSpin = 1u << 2,  ///< spin about z (the only spin in 2D)
  kFixVz = 1u << 3,
  kFixWx = 1u << 4,
  kFixWy = 1u << 5,
  kFixWz = kFixSpin,
};

/// Fixity bit of velocity component c (0 x, 1 y, 2 z).
constexpr std::uint8_t fixVelBit(int c) { return c == 0 ? kFixVx : c == 1 ? kFixVy : kFixVz; }

/// Fixity bit of spin component c in dimension D: the one component of 2D is
/// the spin about z; in 3D, c = 0, 1, 2 is the spin about x, y, z.
template <class D>
constexpr std::uint8_t fixSpinBit(int c) {
  if constexpr (D::kSpinDim == 1) return kFixSpin;
  return c == 0 ? kFixWx : c == 1 ? kFixWy : kFixWz;
}

template <class D>
struct ParticleStoreT {
  using Dim = D;
  using Vec = typename D::Vec;
  using Spin = typename D::Spin;

  // Hot state, one entry per particle.
  std::vector<Vec> pos;              ///< centre (unit: m)
  std::vector<Vec> vel;              ///< velocity at the last half step (unit: m/s)
  std::vector<Spin> spin;            ///< angular velocity at the last half step (unit: rad/s)
  std::vector<Spin> angle;           ///< sum of spin dt (unit: rad); an orientation in 2D only
  std::vector<Vec> force;            ///< force accumulator of the current step (unit: N)
  std::vector<Spin> moment;          ///< moment accumulator of the current step (unit: N m)
  std::vector<Real> radius;          ///< (unit: m), > 0
  std::vector<Real> mass;            ///< (unit: kg), includes density scaling
  std::vector<Real> inertia;         ///< m R^2 / 2 disc, 2 m R^2 / 5 sphere (unit: kg m^2)
  std::vector<Real> invMass;         ///< 1/mass, 0 for an infinitely heavy particle
  std::vector<Real> invInertia;      ///< 1/inertia
  std::vector<std::uint8_t> fixity;  ///< FixBits
  std::vector<Vec> fixedVel;         ///< prescribed velocity for fixed components (unit: m/s)
  std::vector<Spin> fixedSpin;       ///< prescribed spin (unit: rad/s)
  std::vector<Vec> appliedForce;     ///< external force added every step, PFC's (unit: N)
  std::vector<Spin> appliedMoment;   ///< external moment added every step (unit: N m)
  std::vector<std::int32_t> group;   ///< group id (fibre, matrix, ...), index into the group names
  std::vector<std::uint32_t> tag;    ///< stable identity
  std::vector<std::uint32_t> tagToIndex;  ///< inverse of tag

  std::size_t size() const { return pos.size(); }

  /// Append a particle at rest and return its tag. density in kg/m^3,
  /// thickness in m (the disc's; a sphere has none).
  std::uint32_t add(Vec x, Real r, Real density, Real thickness, std::int32_t groupId) {
    const Real m = D::mass(density, r, thickness);
    const auto t = static_cast<std::uint32_t>(tagToIndex.size());
    pos.push_back(x);
    vel.push_back({});
    spin.push_back({});
    angle.push_back({});
    force.push_back({});
    moment.push_back({});
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(D::inertia(m, r));
    invMass.push_back(1 / m);
    invInertia.push_back(1 / D::inertia(m, r));
    fixity.push_back(0);
    fixedVel.push_back({});
    fixedSpin.push_back({});
    appliedForce.push_back({});
    appliedMoment.push_back({});
    group.push_back(groupId);
    tag.push_back(t);
    tagToIndex.push_back(static_cast<std::uint32_t>(pos.size() - 1));
    return t;
  }

  std::uint32_t indexOf(std::uint32_t t) const {
    DEBOND_ASSERT(t < tagToIndex.size(), "particle tag in range");
    return tagToIndex[t];
  }

  /// Multiply every mass and inertia by `factor` (density scaling).
  void scaleMass(Real factor) {
    for (std::size_t i = 0; i < size(); ++i) {
      mass[i] *= factor;
      inertia[i] *= factor;
      invMass[i] /= factor;
      invInertia[i] /= factor;
    }
  }

  /// Reorder every array so that new index k holds old index perm[k].
  void permute(std::span<const std::uint32_t> perm) {
    applyPermutation(perm, pos, vel, spin, angle, force, moment, radius, mass, inertia, invMass,
                     invInertia, fixity, fixedVel, fixedSpin, appliedForce, appliedMoment, group,
                     tag);
    for (std::size_t k = 0; k < tag.size(); ++k) tagToIndex[tag[k]] = static_cast<std::uint32_t>(k);
  }
};

/// The disc store of the 2D engine.
using ParticleStore = ParticleStoreT<Dim2>;
/// The sphere store of the 3D engine.
using ParticleStore3 = ParticleStoreT<Dim3>;

}  // namespace debond
