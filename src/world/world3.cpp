// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The step of the sphere world: rebuild the neighbour lists when a particle
// or a wall has moved half the skin, evaluate every interaction (contacts,
// each bond model, wall contacts) in parallel over fixed blocks, on one
// thread straight onto the particles, on several into its own force record
// that the particles gather in record order, integrate with the shared
// particle stage (integrateParticles<Dim3>), then move the walls and book
// the energy. Sums are reduced in block order: bitwise the same on any
// thread count.
#include "world/world3.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/parallel.h"
#include "forces/force_target.h"
#include "laws/linear_slip3.h"
#include "laws/parallel_bond3.h"
#include "particles/integrate.h"
#include "world/broken_pairs.h"
#include "world/world_shared.h"
#include "world/world_tables.h"

namespace debond {

namespace {

constexpr std::size_t kBlock3 = 1024;

Real skinOf(const World3& w) {
  if (w.settings.skin > 0) return w.settings.skin;
  Real r = std::numeric_limits<Real>::infinity();
  for (Real x : w.particles.radius) r = std::min(r, x);
  return w.particles.size() ? 0.4 * r : 0;
}

const LinearContactParams& lawOf(const World3& w, std::int32_t a, std::int32_t b) {
  return w.contactLaw[std::size_t(a) * std::size_t(w.groupCount()) + std::size_t(b)];
}

// The dimension-free bookkeeping (layout, incidence, time step, hand-back).
using namespace shared;

void rebuildContacts3(World3& w, Real skin) {
  const ParticleStore3& P = w.particles;
  // Into the spare store (its vectors keep their capacity from rebuild to
  // rebuild), swapped in at the end.
  ContactStore3& next = w.contactsSpare;
  next.pair.clear();
  w.grid.findPairs(P.pos, P.radius, skin, replacingBondPairs(w), next.pair);
  const std::size_t nc = next.pair.size();
  next.shear.assign(nc, {});
  next.normal.assign(nc, {});
  next.kn.resize(nc);
  next.ks.resize(nc);
  next.mu.resize(nc);
  const ContactStore3& old = w.contacts;
  auto key = [](IndexPair p) { return (std::uint64_t(p.i) << 32) | p.j; };
  std::size_t o = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const auto k = key(next.pair[c]);
    while (o < old.size() && key(old.pair[o]) < k) ++o;
    const bool carried = o < old.size() && key(old.pair[o]) == k;
    if (carried) {
      next.shear[c] = old.shear[o];
      next.normal[c] = old.normal[o];
    }
    const auto [i, j] = next.pair[c];
    const LinearContactParams& law = lawOf(w, P.group[i], P.group[j]);
    next.kn[c] = contactNormalStiffness3(law, P.radius[i], P.radius[j]);
    next.ks[c] = next.kn[c] / law.stiffnessRatio;
    next.mu[c] = law.friction;
    if (!carried) {
      const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
      if (overlap > 0) w.energy.contactFormation += 0.5 * next.kn[c] * overlap * overlap;
    }
  }
  std::swap(w.contacts, next);
}

void rebuildWallContacts3(World3& w, Real skin) {
  const ParticleStore3& P = w.particles;
  WallContactStore3& next = w.wallContactsSpare;
  next.candidate.clear();
  findWallCandidates3(w.walls, P.pos, P.radius, skin, next.candidate, w.nearScratch);
  const std::size_t nc = next.size();
  next.shear.assign(nc, {});
  next.normal.assign(nc, {});
  next.kn.resize(nc);
  next.ks.resize(nc);
  next.mu.resize(nc);
  const WallContactStore3& old = w.wallContacts;
  auto key = [](const WallCandidate3& c) {
    return std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>(c.wall, c.facet, c.sphere);
  };
  std::size_t o = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    const WallCandidate3& k = next.candidate[c];
    while (o < old.size() && key(old.candidate[o]) < key(k)) ++o;
    if (o < old.size() && old.candidate[o] == k) {
      next.shear[c] = old.shear[o];
      next.normal[c] = old.normal[o];
    }
    const LinearContactParams& law = w.walls[k.wall].contact;
    next.kn[c] = wallContactNormalStiffness3(law, P.radius[k.sphere]);
    next.ks[c] = next.kn[c] / law.stiffnessRatio;
    next.mu[c] = law.friction;
  }
  std::swap(w.wallContacts, next);
}

/// The pairs of broken contact-replacing bonds back to the contact list
/// (world/world_shared.h), each a fresh sphere contact of its groups' law.
void handBackBrokenPairs(World3& w) {
  const ParticleStore3& P = w.particles;
  ContactStore3& C = w.contacts;
  shared::handBackBrokenPairs(w, skinOf(w), [&](std::size_t to, IndexPair p) {
    const LinearContactParams& law = lawOf(w, P.group[p.i], P.group[p.j]);
    C.shear[to] = {};
    C.normal[to] = {};
    C.kn[to] = contactNormalStiffness3(law, P.radius[p.i], P.radius[p.j]);
    C.ks[to] = C.kn[to] / law.stiffnessRatio;
    C.mu[to] = law.friction;
  });
}

void rebuild(World3& w) {
  const Real skin = skinOf(w);
  rebuildContacts3(w, skin);
  rebuildWallContacts3(w, skin);
  reserveForHandBack(w);
  rebuildIncidence(w);
  w.posAtRebuild = w.particles.pos;
  w.wallDispAtRebuild.resize(w.walls.size());
  for (std::size_t k = 0; k < w.walls.size(); ++k) w.wallDispAtRebuild[k] = w.walls[k].displacement;
  w.maxDispSq = 0;
  w.needsRebuild = false;
  ++w.rebuildCount;
  reestimateTimeStep(w);
}

bool wallsMovedPastSkin(const World3& w, Real skin) {
  Real wallMax = 0;
  for (std::size_t k = 0; k < w.walls.size(); ++k)
    wallMax = std::max(wallMax, length(w.walls[k].displacement - w.wallDispAtRebuild[k]));
  const Real particleMax = std::sqrt(w.maxDispSq);
  return 2 * particleMax > skin || particleMax + wallMax > skin;
}

ForceRecord3 recordOf(const ContactFrame3& f, const FrameForce3& q) {
  return {forceOnJ(f, q), momentOnI(f, q), momentOnJ(f, q)};
}

/// Block partials of a stage: `count` slots, each block writes its own (no
/// zeroing, no allocation once the vector has grown).
Real* blockPartials(std::vector<Real>& scratch, std::size_t count) {
  if (scratch.size() < count) scratch.resize(count);
  return scratch.data();
}

/// Where a 3D force stage puts an interaction's force (as ForceTarget in 2D):
/// on one thread straight onto the particles, on several into its record for
/// the ordered gather. Each particle receives its contributions in record
/// order either way (contacts, bonds, wall contacts, each in store order),
/// with the same operations as the gather: the same bits.
struct Target3 {
  const Vec3* pos;
  const Vec3* vel;
  const Vec3* spin;
  const Real* radius;
  Vec3* force;
  Vec3* moment;
  ForceRecord3* records;
  bool scatter;

  Target3(ParticleStore3& p, ForceRecord3* recordsOut, bool scatterToParticles)
      : pos(p.pos.data()),
        vel(p.vel.data()),
        spin(p.spin.data()),
        radius(p.radius.data()),
        force(p.force.data()),
        moment(p.moment.data()),
        records(recordsOut),
        scatter(scatterToParticles) {}

  void deliver(std::size_t r, std::uint32_t i, std::uint32_t j, const ForceRecord3& rec) const {
    if (!scatter) {
      records[r] = rec;
      return;
    }
    force[i] -= rec.fj;
    moment[i] += rec.mi;
    force[j] += rec.fj;
    moment[j] += rec.mj;
  }
  /// A wall contact: the sphere j alone.
  void deliverWall(std::size_t r, std::uint32_t j, const ForceRecord3& rec) const {
    if (!scatter) {
      records[r] = rec;
      return;
    }
    force[j] += rec.fj;
    moment[j] += rec.mj;
  }
  void clear(std::size_t r) const {
    if (!scatter) records[r] = {};
  }
};

/// A batch of touching sphere-sphere contacts in lanes (structure of
/// arrays): the inputs gathered from the particles and the contact store,
/// the outputs for the ordered delivery.
struct ContactLanes3 {
  static constexpr std::size_t kSize = 32;
  Real dx[kSize], dy[kSize], dz[kSize], dist[kSize], inv[kSize];
  Real ri[kSize], rj[kSize];
  Real vx[kSize], vy[kSize], vz[kSize];     // v_j - v_i
  Real wix[kSize], wiy[kSize], wiz[kSize];  // spins
  Real wjx[kSize], wjy[kSize], wjz[kSize];
  Real ox[kSize], oy[kSize], oz[kSize];  // the normal of the last step
  Real sx[kSize], sy[kSize], sz[kSize];  // the shear force: in, then out
  Real kn[kSize], ks[kSize], mu[kSize];
  // Out: the normal, the force on j, the moments on i and j, the friction work.
  Real nx[kSize], ny[kSize], nz[kSize];
  Real fx[kSize], fy[kSize], fz[kSize];
  Real mix[kSize], miy[kSize], miz[kSize];
  Real mjx[kSize], mjy[kSize], mjz[kSize];
  Real work[kSize];
  Real general[kSize];  // 1: the lane takes the general (scalar) path (no bytes among the
                        // doubles: GCC 12 does not vectorise the loop then)
};

// Branch-free tests and selects for the vector lanes (the defaulted == of
// Vec3 and a select of whole vectors branch, which stops the vectoriser).
inline bool zeroLane(Vec3 v) { return (v.x == 0) & (v.y == 0) & (v.z == 0); }
inline bool equalLane(Vec3 a, Vec3 b) { return (a.x == b.x) & (a.y == b.y) & (a.z == b.z); }
inline Vec3 selectLane(bool b, Vec3 yes, Vec3 no) {
  return {b ? yes.x : no.x, b ? yes.y : no.y, b ? yes.z : no.z};
}

/// All three components +0 (bit for bit: a -0 is not clear).
inline bool allZeroBits(Vec3 v) {
  return (std::bit_cast<std::uint64_t>(v.x) | std::bit_cast<std::uint64_t>(v.y) |
          std::bit_cast<std::uint64_t>(v.z)) == 0;
}

/// The common case of sphereFrameAt for one lane: the same operations in
/// the same order as the scalar function for a small spin (tanHalfStep by
/// its series, 1 / (1 + t^2) by its series) and a tilt under a quarter turn
/// by its series (or none), without branches. `common` is false off that
/// case (or at a zero distance): the lane then takes the scalar path.
struct LaneFrame3 {
  Vec3 n, dUs, dTheta, axis;
  Real overlap, armI, armJ, dUn, spinCos, spinSin, tiltCos, along;
  bool noTilt, common;
};

inline LaneFrame3 laneFrame3(Vec3 d, Real dist, Real inv, Real ri, Real rj, Vec3 dv, Vec3 wi,
                             Vec3 wj, Vec3 nOld, Real dt) {
  LaneFrame3 F;
  F.n = inv * d;
  F.overlap = ri + rj - dist;
  F.armI = ri - 0.5 * F.overlap;
  F.armJ = rj - 0.5 * F.overlap;
  const Vec3 vrel = dv - cross(F.armJ * wj + F.armI * wi, F.n);
  const Real vn = dot(vrel, F.n);
  F.dUn = -vn * dt;
  F.dUs = (vrel - vn * F.n) * dt;
  F.dTheta = (wj - wi) * dt;
  // The spin (setCarry's series branch).
  const Vec3 meanSpin = 0.5 * (wi + wj);
  const Real w2 = lengthSq(meanSpin);
  const Real x2 = 0.25 * w2 * dt * dt;
  const Real t =
      0.5 * dt * dot(meanSpin, F.n) * (1 + x2 * (1.0 / 3 + x2 * (2.0 / 15 + x2 * (17.0 / 315))));
  const Real t2 = t * t;
  const Real invT = 1 - t2 * (1 - t2 * (1 - t2 * (1 - t2)));
  F.spinCos = (1 - t2) * invT;
  F.spinSin = 2 * t * invT;
  // The tilt (setCarry's quarter-turn branch).
  F.axis = cross(nOld, F.n);
  F.tiltCos = dot(nOld, F.n);
  const Real q = 0.25 * lengthSq(F.n - nOld);
  F.along = 0.5 * (1 + q * (1 + q * (1 + q * (1 + q))));
  F.noTilt = zeroLane(nOld) | equalLane(nOld, F.n) | zeroLane(F.axis);
  F.common = (x2 < 1e-4) & (t2 < 1e-4) & (dist > 0) & (F.noTilt | ((F.tiltCos > 0) & (q < 1e-4)));
  return F;
}

/// carry() of a lane's frame, without branches.
inline Vec3 laneCarry(const LaneFrame3& F, Vec3 stored) {
  const Vec3 tilted =
      F.tiltCos * stored + cross(F.axis, stored) + (F.along * dot(F.axis, stored)) * F.axis;
  const Vec3 v = selectLane(F.noTilt, stored, tilted);
  const Vec3 pr = v - dot(v, F.n) * F.n;
  const Vec3 spun = F.spinCos * pr + F.spinSin * cross(F.n, pr);
  return selectLane(zeroLane(stored), Vec3{}, selectLane(F.spinSin == 0, pr, spun));
}

/// The common case of sphereFrameAt + linearSlip3 on every lane (with a
/// positive overlap), without branches so that the loop runs in vector
/// lanes. A lane off that case is marked `general` and left to the scalar
/// functions.
void contactLanes3(ContactLanes3& L, std::size_t count, Real dt) {
  // No "omp simd" here: with it GCC 12 gives up on this loop, without it
  // the loop runs in 64-byte vectors.
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 wi{L.wix[k], L.wiy[k], L.wiz[k]}, wj{L.wjx[k], L.wjy[k], L.wjz[k]};
    const LaneFrame3 F =
        laneFrame3({L.dx[k], L.dy[k], L.dz[k]}, L.dist[k], L.inv[k], L.ri[k], L.rj[k],
                   {L.vx[k], L.vy[k], L.vz[k]}, wi, wj, {L.ox[k], L.oy[k], L.oz[k]}, dt);
    const Vec3 n = F.n;
    // The carry of the stored shear force, then the slip.
    const Vec3 old = laneCarry(F, {L.sx[k], L.sy[k], L.sz[k]});
    const Real normal = L.kn[k] * F.overlap;
    const Vec3 trial = old - L.ks[k] * F.dUs;
    const Real limit = L.mu[k] * normal;
    const Real trial2 = lengthSq(trial);
    const bool slips = trial2 > limit * limit;
    const Vec3 capped = (limit / std::sqrt(trial2)) * trial;
    const Vec3 shear = selectLane(slips, capped, trial);
    L.work[k] = slips ? 0.5 * dot(old + capped, trial - capped) / L.ks[k] : 0;
    L.general[k] = F.common & (F.overlap > 0) ? 0 : 1;
    L.sx[k] = shear.x;
    L.sy[k] = shear.y;
    L.sz[k] = shear.z;
    L.nx[k] = n.x;
    L.ny[k] = n.y;
    L.nz[k] = n.z;
    const Vec3 fj = normal * n + shear;
    const Vec3 arm = cross(n, shear);
    const Vec3 mi = Vec3{} - F.armI * arm;  // momentOnI with no bond moment: -0 - a_i n x Fs
    const Vec3 mj = Vec3{} - F.armJ * arm;
    L.fx[k] = fj.x;
    L.fy[k] = fj.y;
    L.fz[k] = fj.z;
    L.mix[k] = mi.x;
    L.miy[k] = mi.y;
    L.miz[k] = mi.z;
    L.mjx[k] = mj.x;
    L.mjy[k] = mj.y;
    L.mjz[k] = mj.z;
  }
}

/// A batch of intact parallel bonds in lanes: the frame's inputs, the
/// bond's state and constants; the new state and the forces out.
struct ParallelBondLanes3 {
  static constexpr std::size_t kSize = 32;
  Real dx[kSize], dy[kSize], dz[kSize], dist[kSize], inv[kSize];
  Real ri[kSize], rj[kSize];
  Real vx[kSize], vy[kSize], vz[kSize];
  Real wix[kSize], wiy[kSize], wiz[kSize];
  Real wjx[kSize], wjy[kSize], wjz[kSize];
  Real ox[kSize], oy[kSize], oz[kSize];  // normalDir in, the new normal out
  Real normal[kSize], twist[kSize];      // in and out
  Real sx[kSize], sy[kSize], sz[kSize];  // shear force in and out
  Real bx[kSize], by[kSize], bz[kSize];  // bending moment in and out
  Real kn[kSize], ks[kSize], kTwist[kSize], kBend[kSize];
  Real tensileForce[kSize], bendArm[kSize], twistArm[kSize], shearForce[kSize], shearSlope[kSize];
  Real fx[kSize], fy[kSize], fz[kSize];
  Real mix[kSize], miy[kSize], miz[kSize];
  Real mjx[kSize], mjy[kSize], mjz[kSize];
  Real general[kSize];  // 1: the scalar path (off the frame's common case, or the bond breaks)
};

/// Lane k of a batch's frame inputs (ContactLanes3 or ParallelBondLanes3):
/// the centre offset and its square, the radii, the velocity difference,
/// both spins and the normal of the last step.
template <class Lanes>
inline void gatherFrameInputs(Lanes& L, std::size_t k, Vec3 d, Real d2, Real ri, Real rj, Vec3 dv,
                              Vec3 wi, Vec3 wj, Vec3 nOld) {
  L.dx[k] = d.x;
  L.dy[k] = d.y;
  L.dz[k] = d.z;
  L.dist[k] = d2;
  L.ri[k] = ri;
  L.rj[k] = rj;
  L.vx[k] = dv.x;
  L.vy[k] = dv.y;
  L.vz[k] = dv.z;
  L.wix[k] = wi.x;
  L.wiy[k] = wi.y;
  L.wiz[k] = wi.z;
  L.wjx[k] = wj.x;
  L.wjy[k] = wj.y;
  L.wjz[k] = wj.z;
  L.ox[k] = nOld.x;
  L.oy[k] = nOld.y;
  L.oz[k] = nOld.z;
}

/// ParallelBond3::step for the lanes that stay elastic, without branches
/// (ParallelBond3::elasticStep's operations, the frame of laneFrame3). A
/// lane whose bond breaks, or off the frame's common case, is marked
/// `general` and its state left alone for the scalar step.
void parallelBondLanes3(ParallelBondLanes3& L, std::size_t count, Real dt) {
  for (std::size_t k = 0; k < count; ++k) {
    const Vec3 wi{L.wix[k], L.wiy[k], L.wiz[k]}, wj{L.wjx[k], L.wjy[k], L.wjz[k]};
    const LaneFrame3 F =
        laneFrame3({L.dx[k], L.dy[k], L.dz[k]}, L.dist[k], L.inv[k], L.ri[k], L.rj[k],
                   {L.vx[k], L.vy[k], L.vz[k]}, wi, wj, {L.ox[k], L.oy[k], L.oz[k]}, dt);
    const Vec3 n = F.n;
    const Real normal = L.normal[k] + L.kn[k] * F.dUn;
    const Vec3 shear = laneCarry(F, {L.sx[k], L.sy[k], L.sz[k]}) - L.ks[k] * F.dUs;
    const Real twistTurn = dot(F.dTheta, n);
    const Real twist = L.twist[k] - L.kTwist[k] * twistTurn;
    const Vec3 bend =
        laneCarry(F, {L.bx[k], L.by[k], L.bz[k]}) - L.kBend[k] * (F.dTheta - twistTurn * n);
    const Real tensileRest = L.tensileForce[k] + normal;
    const bool tensileFailure =
        (tensileRest <= 0) |
        (L.bendArm[k] * L.bendArm[k] * lengthSq(bend) >= tensileRest * tensileRest);
    const Real limit = L.shearForce[k] + L.shearSlope[k] * normal;
    const Real shearRest = (limit > 0 ? limit : 0) - L.twistArm[k] * std::abs(twist);
    const bool shearFailure = (shearRest <= 0) | (lengthSq(shear) >= shearRest * shearRest);
    L.general[k] = F.common & !(tensileFailure | shearFailure) ? 0 : 1;
    L.normal[k] = normal;
    L.twist[k] = twist;
    L.sx[k] = shear.x;
    L.sy[k] = shear.y;
    L.sz[k] = shear.z;
    L.bx[k] = bend.x;
    L.by[k] = bend.y;
    L.bz[k] = bend.z;
    L.ox[k] = n.x;
    L.oy[k] = n.y;
    L.oz[k] = n.z;
    const Vec3 moment = twist * n + bend;
    const Vec3 fj = normal * n + shear;
    const Vec3 arm = cross(n, shear);
    const Vec3 mi = -moment - F.armI * arm;
    const Vec3 mj = moment - F.armJ * arm;
    L.fx[k] = fj.x;
    L.fy[k] = fj.y;
    L.fz[k] = fj.z;
    L.mix[k] = mi.x;
    L.miy[k] = mi.y;
    L.miz[k] = mi.z;
    L.mjx[k] = mj.x;
    L.mjy[k] = mj.y;
    L.mjz[k] = mj.z;
  }
}

/// Sphere-sphere contacts into their records (or onto the particles);
/// returns the friction work. In batches: the touching candidates first
/// (most candidates do not touch: no frame for them), their distances, the
/// laws in vector lanes (contactLanes3; the rare lanes off its common case
/// through the scalar sphereFrameAt and linearSlip3), then the delivery in
/// candidate order.
Real evaluateContacts3(World3& w, const Target3& target) {
  ContactStore3& C = w.contacts;
  const std::size_t blocks = blockCount(C.size(), kBlock3);
  Real* partial = blockPartials(w.blockScratch, blocks);
  const Real dt = w.dt;
  parallelForBlocks(C.size(), kBlock3, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    const Target3 t = target;
    const IndexPair* pair = C.pair.data();
    Vec3* shear = C.shear.data();
    Vec3* normal = C.normal.data();
    const Real *kn = C.kn.data(), *ks = C.ks.data(), *mu = C.mu.data();
    Real friction = 0;
    constexpr std::size_t kLanes = ContactLanes3::kSize;
    std::uint32_t touching[kLanes];
    ContactLanes3 L;
    std::size_t next = begin;
    while (next < end) {
      // Gather up to kLanes touching candidates.
      std::size_t count = 0;
      for (; next < end && count < kLanes; ++next) {
        const std::size_t c = next;
        const auto [i, j] = pair[c];
        const Real reach = t.radius[i] + t.radius[j];
        const Vec3 d = t.pos[j] - t.pos[i];
        const Real d2 = lengthSq(d);
        if (d2 >= reach * reach) {
          // Most candidates stay apart from step to step: their history is
          // already clear, and not writing it again keeps those cache lines
          // clean (the same values either way).
          if (!allZeroBits(shear[c]) | !allZeroBits(normal[c])) {
            shear[c] = {};
            normal[c] = {};
          }
          t.clear(c);
          continue;
        }
        touching[count] = static_cast<std::uint32_t>(c);
        const Vec3 dv = t.vel[j] - t.vel[i];
        const Vec3 wi = t.spin[i], wj = t.spin[j], o = normal[c], sh = shear[c];
        gatherFrameInputs(L, count, d, d2, t.radius[i], t.radius[j], dv, wi, wj, o);
        L.sx[count] = sh.x;
        L.sy[count] = sh.y;
        L.sz[count] = sh.z;
        L.kn[count] = kn[c];
        L.ks[count] = ks[c];
        L.mu[count] = mu[c];
        ++count;
      }
#pragma omp simd
      for (std::size_t k = 0; k < count; ++k) {
        const Real d = std::sqrt(L.dist[k]);
        L.dist[k] = d;
        L.inv[k] = d > 0 ? 1 / d : 0;
      }
      contactLanes3(L, count, dt);
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t c = touching[k];
        const auto [i, j] = pair[c];
        if (L.general[k] != 0) {
          const ContactFrame3 f =
              sphereFrameAt(t.pos[i], {L.dx[k], L.dy[k], L.dz[k]}, L.dist[k], L.inv[k], t.radius[i],
                            t.radius[j], t.vel[i], t.vel[j], t.spin[i], t.spin[j], dt, normal[c]);
          const LinearSlipResult3 r = linearSlip3(kn[c], ks[c], mu[c], f, shear[c]);
          normal[c] = f.n;
          friction += r.frictionWork;
          t.deliver(c, i, j, recordOf(f, r.force));
          continue;
        }
        shear[c] = {L.sx[k], L.sy[k], L.sz[k]};
        normal[c] = {L.nx[k], L.ny[k], L.nz[k]};
        friction += L.work[k];
        t.deliver(c, i, j,
                  {{L.fx[k], L.fy[k], L.fz[k]},
                   {L.mix[k], L.miy[k], L.miz[k]},
                   {L.mjx[k], L.mjy[k], L.mjz[k]}});
      }
    }
    partial[blk] = friction;
  });
  return sumBlocks(w.blockScratch, blocks);
}

/// One block [begin, end) of a parallel-bond store: the intact bonds in
/// batches through parallelBondLanes3 (the breaking ones, and the rare
/// lanes off the frame's common case, through the scalar step), delivered
/// in bond order.
template <class Store>
void parallelBondBlock3(const Target3& t, Store& B, std::size_t offset, std::size_t begin,
                        std::size_t end, Real dt, Real& dissipated, Real& flagged) {
  const std::uint32_t *bi = B.i.data(), *bj = B.j.data();
  BondState3* state = B.state.data();
  const ParallelBond3::Coeffs* coeffs = B.coeffs.data();
  constexpr std::size_t kLanes = ParallelBondLanes3::kSize;
  std::uint32_t active[kLanes];
  ParallelBondLanes3 L;
  std::size_t next = begin;
  while (next < end) {
    std::size_t count = 0;
    for (; next < end && count < kLanes; ++next) {
      const std::size_t b = next;
      const BondState3& s = state[b];
      if (s.status == BondStatus::Broken) {
        t.clear(offset + b);
        continue;
      }
      const std::uint32_t i = bi[b], j = bj[b];
      active[count] = static_cast<std::uint32_t>(b);
      const Vec3 d = t.pos[j] - t.pos[i];
      const Vec3 dv = t.vel[j] - t.vel[i];
      const Vec3 wi = t.spin[i], wj = t.spin[j];
      const ParallelBond3::Coeffs& c = coeffs[b];
      gatherFrameInputs(L, count, d, lengthSq(d), t.radius[i], t.radius[j], dv, wi, wj,
                        s.normalDir);
      L.normal[count] = s.normal;
      L.twist[count] = s.twist;
      L.sx[count] = s.shear.x;
      L.sy[count] = s.shear.y;
      L.sz[count] = s.shear.z;
      L.bx[count] = s.bend.x;
      L.by[count] = s.bend.y;
      L.bz[count] = s.bend.z;
      L.kn[count] = c.kn;
      L.ks[count] = c.ks;
      L.kTwist[count] = c.kTwist;
      L.kBend[count] = c.kBend;
      L.tensileForce[count] = c.tensileForce;
      L.bendArm[count] = c.bendArm;
      L.twistArm[count] = c.twistArm;
      L.shearForce[count] = c.shearForce;
      L.shearSlope[count] = c.shearSlope;
      ++count;
    }
#pragma omp simd
    for (std::size_t k = 0; k < count; ++k) {
      const Real d = std::sqrt(L.dist[k]);
      L.dist[k] = d;
      L.inv[k] = d > 0 ? 1 / d : 0;
    }
    parallelBondLanes3(L, count, dt);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t b = active[k];
      const std::uint32_t i = bi[b], j = bj[b];
      BondState3& s = state[b];
      if (L.general[k] != 0) {
        const ContactFrame3 f =
            sphereFrameAt(t.pos[i], {L.dx[k], L.dy[k], L.dz[k]}, L.dist[k], L.inv[k], t.radius[i],
                          t.radius[j], t.vel[i], t.vel[j], t.spin[i], t.spin[j], dt, s.normalDir);
        const BondStepResult3 r = ParallelBond3::step(coeffs[b], f, s);
        dissipated += r.dissipated;
        if (r.yielded || r.broke) flagged = 1;
        t.deliver(offset + b, i, j, recordOf(f, r.force));
        continue;
      }
      s.normal = L.normal[k];
      s.shear = {L.sx[k], L.sy[k], L.sz[k]};
      s.twist = L.twist[k];
      s.bend = {L.bx[k], L.by[k], L.bz[k]};
      s.normalDir = {L.ox[k], L.oy[k], L.oz[k]};
      t.deliver(offset + b, i, j,
                {{L.fx[k], L.fy[k], L.fz[k]},
                 {L.mix[k], L.miy[k], L.miz[k]},
                 {L.mjx[k], L.mjy[k], L.mjz[k]}});
    }
  }
}

/// One bond store into its records (or onto the particles); returns the
/// dissipated work, and sets `events` when a bond yielded or broke.
template <class Store>
Real evaluateBonds3(World3& w, Store& B, const Target3& target, std::size_t offset, bool& events) {
  using M = typename Store::Model;
  const std::size_t blocks = blockCount(B.size(), kBlock3);
  Real* partial = blockPartials(w.blockScratch, 2 * blocks);
  const Real dt = w.dt;
  parallelForBlocks(B.size(), kBlock3, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    const Target3 t = target;
    const std::uint32_t *bi = B.i.data(), *bj = B.j.data();
    BondState3* state = B.state.data();
    const typename M::Coeffs* coeffs = B.coeffs.data();
    Real dissipated = 0, flagged = 0;
    if constexpr (std::is_same_v<M, ParallelBond3>) {
      parallelBondBlock3(t, B, offset, begin, end, dt, dissipated, flagged);
      partial[2 * blk] = dissipated;
      partial[2 * blk + 1] = flagged;
      return;
    }
    for (std::size_t b = begin; b < end; ++b) {
      BondState3& s = state[b];
      if (s.status == BondStatus::Broken) {
        t.clear(offset + b);
        continue;
      }
      const std::uint32_t i = bi[b], j = bj[b];
      const ContactFrame3 f = sphereFrame(t.pos[i], t.pos[j], t.radius[i], t.radius[j], t.vel[i],
                                          t.vel[j], t.spin[i], t.spin[j], dt, s.normalDir);
      const BondStepResult3 r = M::step(coeffs[b], f, s);
      dissipated += r.dissipated;
      if (r.yielded || r.broke) flagged = 1;
      t.deliver(offset + b, i, j, recordOf(f, r.force));
    }
    partial[2 * blk] = dissipated;
    partial[2 * blk + 1] = flagged;
  });
  Real dissipated = 0;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    dissipated += partial[2 * blk];
    events = events || partial[2 * blk + 1] != 0;
  }
  return dissipated;
}

/// Sphere-facet contacts into their records or onto the spheres (the sphere
/// plays j); the walls' loads summed in candidate order, at the contact
/// point of the force pass. Returns the friction work.
Real evaluateWallContacts3(World3& w, const Target3& target, std::size_t offset) {
  WallContactStore3& C = w.wallContacts;
  const std::size_t blocks = blockCount(C.size(), kBlock3);
  Real* partial = blockPartials(w.blockScratch, blocks);
  if (w.wallPointScratch.size() < C.size()) w.wallPointScratch.resize(C.size());
  Vec3* point = w.wallPointScratch.data();
  for (Wall3& wall : w.walls) wall.load = {};
  const Real dt = w.dt;
  const bool scatter = target.scatter;
  // One thread: the walls' loads summed here, in candidate order; several:
  // afterwards, in the same order and with the same operations.
  auto addLoad = [&w](const WallCandidate3& k, Vec3 at, const ForceRecord3& r) {
    if (r.fj == Vec3{} && r.mj == Vec3{}) return;
    Wall3& wall = w.walls[k.wall];
    addWallContactForce(wall.load, wall.momentCentre(), at, -r.fj);
  };
  parallelForBlocks(C.size(), kBlock3, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    const Target3 t = target;
    Real friction = 0;
    for (std::size_t c = begin; c < end; ++c) {
      const WallCandidate3& k = C.candidate[c];
      const Wall3& wall = w.walls[k.wall];
      const std::uint32_t p = k.sphere;
      WallPoint3 at;
      if (!wallContactPoint3(wall, k.facet, t.pos[p], at) || !(at.distance < t.radius[p])) {
        C.shear[c] = {};
        C.normal[c] = {};
        t.clear(offset + c);
        continue;
      }
      const ContactFrame3 f = makeWallFrame3(at.point, wall.velocity, t.pos[p], t.radius[p],
                                             t.vel[p], t.spin[p], dt, C.normal[c]);
      const LinearSlipResult3 r = linearSlip3(C.kn[c], C.ks[c], C.mu[c], f, C.shear[c]);
      C.normal[c] = f.n;
      friction += r.frictionWork;
      const ForceRecord3 rec = recordOf(f, r.force);
      t.deliverWall(offset + c, p, rec);
      if (scatter)
        addLoad(k, at.point, rec);
      else
        point[c] = at.point;
    }
    partial[blk] = friction;
  });
  if (!scatter) {
    const ForceRecord3* rec = w.records.data() + offset;
    for (std::size_t c = 0; c < C.size(); ++c) addLoad(C.candidate[c], point[c], rec[c]);
  }
  return sumBlocks(w.blockScratch, blocks);
}

}  // namespace

std::int32_t World3::group(const std::string& name) { return findOrAddGroup(*this, name); }

void World3::setContactLaw(std::int32_t a, std::int32_t b, const LinearContactParams& p) {
  setGroupContactLaw(*this, a, b, p);
}

void World3::setContactLawAll(const LinearContactParams& p) {
  for (auto& law : contactLaw) law = p;
}

BondKindId World3::bondKind(const std::string& name) { return findOrAddBondKind(*this, name); }

Real estimateTimeStep(const World3& w) {
  std::vector<Real> k, kRot;
  return estimateTimeStepInto(w, k, kRot);
}

void restoreDerived(World3& w) {
  rebuildIncidence(w);
  countBonds(w);
  w.needsRebuild = false;
}

std::vector<std::string> initialize(World3& w) {
  std::vector<std::string> problems;
  const World3Settings& s = w.settings;
  if (s.localDamping < 0 || s.localDamping >= 1)
    problems.push_back("local damping must be in [0, 1)");
  if (s.viscousDamping < 0) problems.push_back("viscous damping must be >= 0");
  if (!(s.timeStepSafety > 0 && s.timeStepSafety <= 1))
    problems.push_back("time step safety must be in (0, 1]");
  if (w.groupNames.empty()) w.group("default");
  for (std::size_t p = 0; p < w.particles.size(); ++p) {
    if (!(w.particles.radius[p] > 0))
      problems.push_back(fmt::format("particle {} has radius <= 0", p));
    if (w.particles.group[p] < 0 || w.particles.group[p] >= w.groupCount())
      problems.push_back(fmt::format("particle {} has an unknown group", p));
    if (!problems.empty()) break;
  }
  for (const auto& law : w.contactLaw)
    for (auto& e : law.validate()) problems.push_back("contact law: " + e);
  for (Wall3& wall : w.walls) {
    if (!wall.finalized)
      for (auto& e : finalizeWall3(wall))
        problems.push_back(fmt::format("wall '{}': {}", wall.name, e));
    for (auto& e : wall.contact.validate())
      problems.push_back(fmt::format("wall '{}': {}", wall.name, e));
  }
  if (!problems.empty()) return problems;
  w.needsRebuild = true;
  rebuild(w);
  if (s.fixedTimeStep > 2 * w.dtEstimate)
    problems.push_back(fmt::format(
        "the fixed time step {:.3e} s is above the stability limit {:.3e} s of the leapfrog",
        s.fixedTimeStep, 2 * w.dtEstimate));
  countBonds(w);
  resetEnergy(w);
  return problems;
}

std::uint32_t step(World3& w) {
  std::uint32_t status = kStepOk;
  if (w.needsRebuild || wallsMovedPastSkin(w, skinOf(w))) rebuild(w);
  if (w.settings.fixedTimeStep > 0 && w.settings.fixedTimeStep > w.dtEstimate) {
    status |= kStepDtAboveEstimate;
    if (w.settings.fixedTimeStep > 2 * w.dtEstimate) status |= kStepDtUnstable;
  }
  const auto L = layoutOf(w);
  const bool scatter = omp_get_max_threads() == 1;
  if (scatter) {
    std::fill(w.particles.force.begin(), w.particles.force.end(), Vec3{});
    std::fill(w.particles.moment.begin(), w.particles.moment.end(), Vec3{});
  }
  const Target3 target(w.particles, w.records.data(), scatter);
  Real friction = evaluateContacts3(w, target);
  Real dissipated = 0;
  bool events = false;
  std::size_t m = 0;
  forEachStore(w.bonds, [&](auto& store) {
    dissipated += evaluateBonds3(w, store, target, L.bondOffset[m++], events);
  });
  friction += evaluateWallContacts3(w, target, L.walls);

  const IntegrationSettingsT<Dim3> integration{w.dt, w.settings.localDamping,
                                               w.settings.viscousDamping, w.settings.gravity,
                                               w.posAtRebuild.data()};
  const ForceGatherT<Dim3> gather =
      scatter ? ForceGatherT<Dim3>{}
              : ForceGatherT<Dim3>{w.records.data(), w.incidenceStart.data(), w.incidence.data()};
  const ParticleStageTotals pt =
      integrateParticles<Dim3>(w.particles, integration, gather, w.blockScratch);

  // Walls: the work of the force the spheres felt over this step, then move.
  Real wallWork = 0;
  for (Wall3& wall : w.walls) {
    wallWork -= dot(wall.load.force, wall.velocity) * w.dt;
    advanceWall3(wall, w.dt);
  }

  EnergyLedger& E = w.energy;
  E.kinetic = pt.kinetic;
  E.damping += pt.damping;
  E.fixityWork += pt.fixity;
  E.bodyWork += pt.body;
  E.wallWork += wallWork;
  E.friction += friction;
  E.softening += dissipated;
  w.maxDispSq = pt.maxDispSq;
  if (events) {
    const std::uint64_t brokenBefore = w.bondCounts.total(BondStatus::Broken);
    countBonds(w);
    // A broken bond's pair becomes an ordinary contact, in place.
    if (w.bondCounts.total(BondStatus::Broken) != brokenBefore) handBackBrokenPairs(w);
  }
  w.time += w.dt;
  ++w.stepCount;
  if (!pt.finite) status |= kStepNaN;
  const Real budget = std::abs(E.input()) + std::abs(E.initial);
  if (E.kinetic > w.settings.blowUpRatio * budget && E.kinetic > 1e-300 && w.stepCount > 1)
    status |= kStepEnergyBlowUp;
  return status;
}

std::uint32_t run(World3& w, std::int64_t n) {
  std::uint32_t all = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t s = step(w);
    all |= s;
    if (s & kStepFailure) break;
  }
  return all;
}

void updateStrainEnergy(World3& w) {
  const ParticleStore3& P = w.particles;
  Real e = 0;
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
    e += linearStrainEnergy3(w.contacts.kn[c], w.contacts.ks[c], overlap, w.contacts.shear[c]);
  }
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b)
      if (store.state[b].status != BondStatus::Broken)
        e += M::strainEnergy(store.coeffs[b], store.state[b]);
  });
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const WallCandidate3& k = w.wallContacts.candidate[c];
    WallPoint3 at;
    if (!wallContactPoint3(w.walls[k.wall], k.facet, P.pos[k.sphere], at)) continue;
    e += linearStrainEnergy3(w.wallContacts.kn[c], w.wallContacts.ks[c],
                             P.radius[k.sphere] - at.distance, w.wallContacts.shear[c]);
  }
  w.energy.strain = e;
}

void resetEnergy(World3& w) {
  EnergyLedger& E = w.energy;
  updateStrainEnergy(w);
  const ParticleStore3& P = w.particles;
  Real kin = 0;
  for (std::size_t p = 0; p < P.size(); ++p)
    kin += 0.5 * P.mass[p] * lengthSq(P.vel[p]) + 0.5 * P.inertia[p] * lengthSq(P.spin[p]);
  const Real strain = E.strain;
  E = {};
  E.kinetic = kin;
  E.strain = strain;
  E.initial = kin + strain;
}

void countBonds(World3& w) { countBondsByKind(w); }

}  // namespace debond
