// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The particle stage of a step: the interaction forces summed per particle
// (gathered from the records in record order when several threads made
// them), body forces, damping and the leapfrog update, with the energy terms
// of the step. In parallel over fixed blocks of particles; the blocks' sums
// are reduced in block order.
#pragma once

#include <cstdint>
#include <vector>

#include "particles/force_record.h"
#include "particles/particle_store.h"

namespace debond {

/// Particles per block of the particle stage.
inline constexpr std::size_t kParticleBlock = 2048;

template <class D>
struct IntegrationSettingsT {
  Real dt = 0;                                    ///< (unit: s)
  Real localDamping = 0;                          ///< alpha, in [0, 1)
  Real viscousDamping = 0;                        ///< c (unit: 1/s)
  typename D::Vec gravity;                        ///< (unit: m/s^2)
  const typename D::Vec* posAtRebuild = nullptr;  ///< positions at the last rebuild (skin check)
};
using IntegrationSettings = IntegrationSettingsT<Dim2>;

/// Where the interaction forces are: already on the particles (records ==
/// nullptr: one thread scattered them), or in records that touch particle p
/// at incidence[start[p] .. start[p + 1]), each entry (record << 1) | isJ.
template <class D>
struct ForceGatherT {
  const ForceRecordT<D>* records = nullptr;
  const std::uint32_t* start = nullptr;
  const std::uint32_t* incidence = nullptr;
};
using ForceGather = ForceGatherT<Dim2>;

struct ParticleStageTotals {
  Real kinetic = 0, damping = 0, fixity = 0, body = 0, maxDispSq = 0;
  bool finite = true;
};

/// One step of every particle; the energy terms and the largest squared
/// displacement since the last rebuild come back in the totals.
/// Instantiated for Dim2 and Dim3.
template <class D>
ParticleStageTotals integrateParticles(ParticleStoreT<D>& P,
                                       const IntegrationSettingsT<D>& settings,
                                       const ForceGatherT<D>& gather, std::vector<Real>& scratch);

}  // namespace debond
