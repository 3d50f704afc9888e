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
/// thread count.
void advanceParticles(ParticleStore& P, const Vec2* posAtRebuild, std::size_t begin,
                      std::size_t end, Real dt, Real alpha, Real c, Vec2 g, ParticleSums& sums) {
  // Vec2 arrays as interleaved scalars, and the one-byte fixity flags
  // widened chunk by chunk: with bytes among the doubles GCC 12 does not
  // vectorise the loop.
  Real* __restrict force = &P.force.data()->x;
  Spin* __restrict moment = P.moment.data();
  Real* __restrict pos = &P.pos.data()->x;
  Real* __restrict vel = &P.vel.data()->x;
  Spin* __restrict spin = P.spin.data();
  Real* __restrict angle = P.angle.data();
  const Real* __restrict massOf = P.mass.data();
  const Real* __restrict inertiaOf = P.inertia.data();
  const Real* __restrict invMass = P.invMass.data();
  const Real* __restrict invInertia = P.invInertia.data();
  const Real* __restrict fixedVel = &P.fixedVel.data()->x;
  const Real* __restrict applied = &P.appliedForce.data()->x;
  const Spin* __restrict fixedSpin = P.fixedSpin.data();
  const Spin* __restrict appliedMoment = P.appliedMoment.data();
  const Real* __restrict start = &posAtRebuild->x;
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
      const Real fgx = mass * g.x + applied[2 * p], fgy = mass * g.y + applied[2 * p + 1];
      const Spin mg = appliedMoment[p];
      const Real fx = force[2 * p] + fgx, fy = force[2 * p + 1] + fgy;
      const Spin m = moment[p] + mg;
      force[2 * p] = fx;
      force[2 * p + 1] = fy;
      moment[p] = m;
      const std::uint64_t fixed = fixBits[p - chunk];
      const Real vxOld = vel[2 * p], vyOld = vel[2 * p + 1];
      const Spin wOld = spin[p];
      const Real vx = advance(vxOld, fx, mass, invMass[p], (fixed & kFixVx) != 0, fixedVel[2 * p],
                              alpha, c, dt, damp, fix);
      const Real vy = advance(vyOld, fy, mass, invMass[p], (fixed & kFixVy) != 0,
                              fixedVel[2 * p + 1], alpha, c, dt, damp, fix);
      const Spin wNew = advance(wOld, m, inertiaOf[p], invInertia[p], (fixed & kFixSpin) != 0,
                                fixedSpin[p], alpha, c, dt, damp, fix);
      vel[2 * p] = vx;
      vel[2 * p + 1] = vy;
      spin[p] = wNew;
      const Real x = pos[2 * p] + dt * vx, y = pos[2 * p + 1] + dt * vy;
      pos[2 * p] = x;
      pos[2 * p + 1] = y;
      angle[p] += dt * wNew;
      const Real vxMid = 0.5 * (vxOld + vx), vyMid = 0.5 * (vyOld + vy);
      const Spin wMid = 0.5 * (wOld + wNew);
      kin += 0.5 * mass * (vxMid * vxMid + vyMid * vyMid) + 0.5 * inertiaOf[p] * wMid * wMid;
      body += (fgx * vxMid + fgy * vyMid + mg * wMid) * dt;
      const Real ux = x - start[2 * p], uy = y - start[2 * p + 1];
      disp = std::max(disp, ux * ux + uy * uy);
      // NaN and infinity propagate through the sum: one test per particle
      // (q - q is 0 for every finite q, NaN otherwise).
      const Real probe = x + y + wNew;
      bad = std::max(bad, Real(!(probe - probe == 0)));
    }
  }
  sums = {kin, damp, fix, body, disp, bad};
}

}  // namespace

ParticleStageTotals integrateParticles(ParticleStore& P, const IntegrationSettings& s,
                                       const ForceGather& gather, std::vector<Real>& scratch) {
  const std::size_t n = P.size();
  const std::size_t blocks = blockCount(n, kParticleBlock);
  constexpr int kFields = 6;
  scratch.assign(kFields * std::max<std::size_t>(blocks, 1), 0);
  const Real dt = s.dt, alpha = s.localDamping, c = s.viscousDamping;
  const Vec2 g = s.gravity;
  const bool scatter = gather.records == nullptr;
  const ForceRecord* rec = gather.records;
  parallelForBlocks(n, kParticleBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    if (!scatter) {
      // The ordered gather: each particle's records summed in record order,
      // the same sums the one-thread scatter builds.
      for (std::size_t p = begin; p < end; ++p) {
        Vec2 f{};
        Real m = 0;
        for (std::uint32_t k = gather.start[p]; k < gather.start[p + 1]; ++k) {
          const std::uint32_t e = gather.incidence[k];
          const ForceRecord& r = rec[e >> 1];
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
    advanceParticles(P, s.posAtRebuild, begin, end, dt, alpha, c, g, sums);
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

}  // namespace debond
