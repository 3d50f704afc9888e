// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// ParticleStore: every disc of a simulation as structure-of-arrays. Loops take
// the arrays they need; nothing here knows about contacts or bonds.
// Identity is the tag (stable for the life of a particle); the array index may
// change when particles are re-sorted for cache locality, and `indexOf` maps
// a tag back to its current index.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/assert.h"
#include "core/vec2.h"

namespace debond {

/// Bits of ParticleStore::fixity: a fixed component keeps its prescribed value.
enum FixBits : std::uint8_t {
  kFixVx = 1u << 0,
  kFixVy = 1u << 1,
  kFixSpin = 1u << 2,
};

struct ParticleStore {
  // Hot state, one entry per particle.
  std::vector<Vec2> pos;             ///< centre (unit: m)
  std::vector<Vec2> vel;             ///< velocity at the last half step (unit: m/s)
  std::vector<Spin> spin;            ///< angular velocity at the last half step (unit: rad/s)
  std::vector<Real> angle;           ///< accumulated rotation (unit: rad)
  std::vector<Vec2> force;           ///< force accumulator of the current step (unit: N)
  std::vector<Spin> moment;          ///< moment accumulator of the current step (unit: N m)
  std::vector<Real> radius;          ///< (unit: m), > 0
  std::vector<Real> mass;            ///< (unit: kg), includes density scaling
  std::vector<Real> inertia;         ///< m R^2 / 2 (unit: kg m^2)
  std::vector<Real> invMass;         ///< 1/mass, 0 for an infinitely heavy particle
  std::vector<Real> invInertia;      ///< 1/inertia
  std::vector<std::uint8_t> fixity;  ///< FixBits
  std::vector<Vec2> fixedVel;        ///< prescribed velocity for fixed components (unit: m/s)
  std::vector<Spin> fixedSpin;       ///< prescribed spin (unit: rad/s)
  std::vector<Vec2>
      appliedForce;  ///< external force added every step, PFC's applied force (unit: N)
  std::vector<Spin> appliedMoment;  ///< external moment added every step (unit: N m)
  std::vector<std::int32_t> group;  ///< group id (fibre, matrix, ...), index into World::groupNames
  std::vector<std::uint32_t> tag;   ///< stable identity
  std::vector<std::uint32_t> tagToIndex;  ///< inverse of tag

  std::size_t size() const { return pos.size(); }

  /// Append a disc at rest and return its tag. density in kg/m^3, thickness in m.
  std::uint32_t add(Vec2 x, Real r, Real density, Real thickness, std::int32_t groupId) {
    const Real m = density * kPi * r * r * thickness;
    const auto t = static_cast<std::uint32_t>(tagToIndex.size());
    pos.push_back(x);
    vel.push_back({});
    spin.push_back(0);
    angle.push_back(0);
    force.push_back({});
    moment.push_back(0);
    radius.push_back(r);
    mass.push_back(m);
    inertia.push_back(0.5 * m * r * r);
    invMass.push_back(1 / m);
    invInertia.push_back(1 / (0.5 * m * r * r));
    fixity.push_back(0);
    fixedVel.push_back({});
    fixedSpin.push_back(0);
    appliedForce.push_back({});
    appliedMoment.push_back(0);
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
  void permute(std::span<const std::uint32_t> perm);
};

}  // namespace debond
