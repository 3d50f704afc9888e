// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "particles/integrate.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace debond {

namespace {

/// Damping force of one component (docs/models.md section 2).
inline Real dampingForce(Real force, Real v, Real mass, Real alpha, Real c) {
  // Branch-free sign: the sign of v is random from particle to particle, and
  // a mispredicted branch per component costs more than the whole update.
  const Real sign = Real(v > 0) - Real(v < 0);
  return -alpha * std::abs(force) * sign - c * mass * v;
}

/// One velocity component's leapfrog update; returns the new velocity and
/// books the work of damping or of the prescribed value. Branch-free (both
/// outcomes formed, one kept: the values of the branches) so that the
/// particle loop vectorises.
inline Real advance(Real vOld, Real force, Real mass, Real invMass, bool fixed, Real prescribed,
                    Real alpha, Real c, Real dt, Real& damping, Real& fixity) {
  const Real reaction = mass * (prescribed - vOld) / dt - force;
  const Real fd = dampingForce(force, vOld, mass, alpha, c);
  const Real vFree = vOld + dt * (force + fd) * invMass;
  fixity += fixed ? reaction * 0.5 * (vOld + prescribed) * dt : Real(0);
  damping -= fixed ? Real(0) : fd * 0.5 * (vOld + vFree) * dt;
  return fixed ? prescribed : vFree;
}

/// The sums of one block of the integration stage.
struct ParticleSums {
  Real kinetic = 0, damping = 0, fixity = 0, body = 0, maxDispSq = 0, bad = 0;
};

/// Leapfrog update of particles [begin, end) whose summed interaction forces
/// are in P.force / P.moment: adds the body forces, damps, integrates and
/// adds the energy terms to `sums`. The loop runs in vector lanes, so the
/// order of the sums depends on the build (the vector width), never on the
/// thread count. Written once for both dimensions: the component loops have
/// constant trip counts (D::kDim, D::kSpinDim) and unroll; every sum starts
/// from its first term, so 2D does the operations it always did.
template <class D>
void advanceParticles(ParticleStoreT<D>& P, const typename D::Vec* posAtRebuild, std::size_t begin,
                      std::size_t end, Real dt, Real alpha, Real c, typename D::Vec gravity,
                      ParticleSums& sums) {
  constexpr int K = D::kDim;
  constexpr int S = D::kSpinDim;
  // Vectors as interleaved scalars, and the one-byte fixity flags widened
  // chunk by chunk: with bytes among the doubles GCC 12 does not vectorise
  // the loop.
  Real* __restrict force = D::components(P.force.data());
  Real* __restrict moment = D::spinComponents(P.moment.data());
  Real* __restrict pos = D::components(P.pos.data());
  Real* __restrict vel = D::components(P.vel.data());
  Real* __restrict spin = D::spinComponents(P.spin.data());
  Real* __restrict angle = D::spinComponents(P.angle.data());
  const Real* __restrict massOf = P.mass.data();
  const Real* __restrict inertiaOf = P.inertia.data();
  const Real* __restrict invMass = P.invMass.data();
  const Real* __restrict invInertia = P.invInertia.data();
  const Real* __restrict fixedVel = D::components(P.fixedVel.data());
  const Real* __restrict applied = D::components(P.appliedForce.data());
  const Real* __restrict fixedSpin = D::spinComponents(P.fixedSpin.data());
  const Real* __restrict appliedMoment = D::spinComponents(P.appliedMoment.data());
  const Real* __restrict start = D::components(posAtRebuild);
  const Real* g = D::components(&gravity);
  constexpr std::size_t kChunk = 256;
  alignas(64) std::uint64_t fixBits[kChunk];
  Real kin = sums.kinetic, damp = sums.damping, fix = sums.fixity, body = sums.body;
  Real disp = sums.maxDispSq, bad = sums.bad;
  for (std::size_t chunk = begin; chunk < end; chunk += kChunk) {
    const std::size_t stop = std::min(end, chunk + kChunk);
    for (std::size_t p = chunk; p < stop; ++p) fixBits[p - chunk] = P.fixity[p];
#pragma omp simd reduction(+ : kin, damp, fix, body) reduction(max : disp, bad)
    for (std::size_t p = chunk; p < stop; ++p) {
      const Real mass = massOf[p];
      const std::uint64_t fixed = fixBits[p - chunk];
      Real fg[K], mg[S], vMid[K], wMid[S];
      Real v2 = 0, w2 = 0, power = 0, u2 = 0, probe = 0;
      for (int k = 0; k < K; ++k) {
        fg[k] = mass * g[k] + applied[K * p + k];
        const Real f = force[K * p + k] + fg[k];
        force[K * p + k] = f;
        const Real vOld = vel[K * p + k];
        const Real v = advance(vOld, f, mass, invMass[p], (fixed & fixVelBit(k)) != 0,
                               fixedVel[K * p + k], alpha, c, dt, damp, fix);
        vel[K * p + k] = v;
        vMid[k] = 0.5 * (vOld + v);
      }
      for (int k = 0; k < S; ++k) {
        mg[k] = appliedMoment[S * p + k];
        const Real m = moment[S * p + k] + mg[k];
        moment[S * p + k] = m;
        const Real wOld = spin[S * p + k];
        const Real w =
            advance(wOld, m, inertiaOf[p], invInertia[p], (fixed & fixSpinBit<D>(k)) != 0,
                    fixedSpin[S * p + k], alpha, c, dt, damp, fix);
        spin[S * p + k] = w;
        angle[S * p + k] += dt * w;
        wMid[k] = 0.5 * (wOld + w);
      }
      for (int k = 0; k < K; ++k) {
        const Real x = pos[K * p + k] + dt * vel[K * p + k];
        pos[K * p + k] = x;
        const Real u = x - start[K * p + k];
        v2 = k == 0 ? vMid[k] * vMid[k] : v2 + vMid[k] * vMid[k];
        power = k == 0 ? fg[k] * vMid[k] : power + fg[k] * vMid[k];
        u2 = k == 0 ? u * u : u2 + u * u;
        probe = k == 0 ? x : probe + x;
      }
      for (int k = 0; k < S; ++k) {
        w2 = k == 0 ? wMid[k] * wMid[k] : w2 + wMid[k] * wMid[k];
        power = power + mg[k] * wMid[k];
        probe = probe + spin[S * p + k];
      }
      // 2D keeps its historical form ((I/2) w) w, 3D sums the components first.
      if constexpr (S == 1)
        kin += 0.5 * mass * v2 + 0.5 * inertiaOf[p] * wMid[0] * wMid[0];
      else
        kin += 0.5 * mass * v2 + 0.5 * inertiaOf[p] * w2;
      body += power * dt;
      disp = std::max(disp, u2);
      // NaN and infinity propagate through the sum: one test per particle
      // (q - q is 0 for every finite q, NaN otherwise).
      bad = std::max(bad, Real(!(probe - probe == 0)));
    }
  }
  sums = {kin, damp, fix, body, disp, bad};
}

}  // namespace

template <class D>
ParticleStageTotals integrateParticles(ParticleStoreT<D>& P, const IntegrationSettingsT<D>& s,
                                       const ForceGatherT<D>& gather, std::vector<Real>& scratch) {
  const std::size_t n = P.size();
  const std::size_t blocks = blockCount(n, kParticleBlock);
  constexpr int kFields = 6;
  scratch.assign(kFields * std::max<std::size_t>(blocks, 1), 0);
  const Real dt = s.dt, alpha = s.localDamping, c = s.viscousDamping;
  const typename D::Vec g = s.gravity;
  const bool scatter = gather.records == nullptr;
  const ForceRecordT<D>* rec = gather.records;
  parallelForBlocks(n, kParticleBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    if (!scatter) {
      // The ordered gather: each particle's records summed in record order,
      // the same sums the one-thread scatter builds.
      for (std::size_t p = begin; p < end; ++p) {
        typename D::Vec f{};
        typename D::Spin m{};
        for (std::uint32_t k = gather.start[p]; k < gather.start[p + 1]; ++k) {
          const std::uint32_t e = gather.incidence[k];
          const ForceRecordT<D>& r = rec[e >> 1];
          if (e & 1u) {
            f += r.fj;
            m += r.mj;
          } else {
            f -= r.fj;
            m += r.mi;
          }
        }
        P.force[p] = f;
        P.moment[p] = m;
      }
    }
    ParticleSums sums;
    advanceParticles<D>(P, s.posAtRebuild, begin, end, dt, alpha, c, g, sums);
    Real* out = &scratch[kFields * blk];
    out[0] = sums.kinetic;
    out[1] = sums.damping;
    out[2] = sums.fixity;
    out[3] = sums.body;
    out[4] = sums.maxDispSq;
    out[5] = sums.bad;
  });
  ParticleStageTotals t;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const Real* in = &scratch[kFields * blk];
    t.kinetic += in[0];
    t.damping += in[1];
    t.fixity += in[2];
    t.body += in[3];
    t.maxDispSq = std::max(t.maxDispSq, in[4]);
    t.finite = t.finite && in[5] == 0;
  }
  return t;
}

template ParticleStageTotals integrateParticles<Dim2>(ParticleStore&, const IntegrationSettings&,
                                                      const ForceGather&, std::vector<Real>&);
template ParticleStageTotals integrateParticles<Dim3>(ParticleStore3&,
                                                      const IntegrationSettingsT<Dim3>&,
                                                      const ForceGatherT<Dim3>&,
                                                      std::vector<Real>&);

}  // namespace debond
