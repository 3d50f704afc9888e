// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The time step (DESIGN.md, "The step"): rebuild the neighbour lists when
// needed, evaluate every interaction into its own force record (contacts,
// each bond model, wall contacts), gather the records per particle in a
// fixed order and integrate, then move the walls, book the energy and apply
// the structural changes that the parallel stages flagged.
//
// Determinism: every parallel stage works on fixed-size blocks and writes
// only its own records or its own block's partial sums; sums are reduced in
// block order. The result is bitwise the same for any thread count.
#include "world/world.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.h"
#include "world/invariants.h"

namespace debond {

namespace {

constexpr std::size_t kBlock = 2048;

/// Sum of per-block partials in block order.
Real sumBlocks(const std::vector<Real>& partial, std::size_t blocks) {
  Real s = 0;
  for (std::size_t b = 0; b < blocks; ++b) s += partial[b];
  return s;
}

Real minRadius(const ParticleStore& p) {
  Real r = std::numeric_limits<Real>::infinity();
  for (Real x : p.radius) r = std::min(r, x);
  return r;
}

Real skinOf(const World& w) {
  if (w.settings.skin > 0) return w.settings.skin;
  return w.particles.size() ? 0.4 * minRadius(w.particles) : 0;
}

const LinearContactParams& lawFor(const World& w, std::int32_t a, std::int32_t b) {
  return w.contactLaw[std::size_t(a) * std::size_t(w.groupCount()) + std::size_t(b)];
}

/// Exclusion list of pairs whose intact bond replaces the linear contact.
ExclusionList replacingBondPairs(const World& w) {
  ExclusionList ex;
  const std::size_t n = w.particles.size();
  std::vector<IndexPair> pairs;
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    if constexpr (M::kReplacesContact) {
      for (std::size_t b = 0; b < store.size(); ++b) {
        if (store.state[b].status == BondStatus::Broken) continue;
        pairs.push_back({std::min(store.i[b], store.j[b]), std::max(store.i[b], store.j[b])});
      }
    }
  });
  if (pairs.empty()) return ex;
  ex.start.assign(n + 1, 0);
  for (auto p : pairs) ++ex.start[p.i + 1];
  for (std::size_t k = 0; k < n; ++k) ex.start[k + 1] += ex.start[k];
  ex.partner.resize(pairs.size());
  std::vector<std::uint32_t> cursor(ex.start.begin(), ex.start.end() - 1);
  for (auto p : pairs) ex.partner[cursor[p.i]++] = p.j;
  return ex;
}

/// Rebuild disc-disc candidates, carrying the shear history over by merging
/// the old and new (i, j)-sorted lists.
void rebuildContacts(World& w, Real skin) {
  const ParticleStore& P = w.particles;
  std::vector<IndexPair> fresh;
  fresh.reserve(w.contacts.size() + 16);
  w.grid.findPairs(P.pos, P.radius, skin, replacingBondPairs(w), fresh);

  ContactStore next;
  next.pair = std::move(fresh);
  const std::size_t nc = next.pair.size();
  next.shear.assign(nc, 0);
  next.kn.resize(nc);
  next.ks.resize(nc);
  next.mu.resize(nc);
  const ContactStore& old = w.contacts;
  std::size_t o = 0;
  auto key = [](IndexPair p) { return (std::uint64_t(p.i) << 32) | p.j; };
  for (std::size_t c = 0; c < nc; ++c) {
    const auto k = key(next.pair[c]);
    while (o < old.size() && key(old.pair[o]) < k) ++o;
    const bool carried = o < old.size() && key(old.pair[o]) == k;
    if (carried) next.shear[c] = old.shear[o];
    const auto [i, j] = next.pair[c];
    const LinearContactParams& law = lawFor(w, P.group[i], P.group[j]);
    next.kn[c] = contactNormalStiffness(law, P.radius[i], P.radius[j], w.settings.thickness);
    next.ks[c] = next.kn[c] / law.stiffnessRatio;
    next.mu[c] = law.friction;
    // A contact that appears already overlapping (the pair of a bond that
    // just broke under compression) starts with spring energy nobody put in.
    if (!carried) {
      const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
      if (overlap > 0) w.energy.contactFormation += 0.5 * next.kn[c] * overlap * overlap;
    }
  }
  w.contacts = std::move(next);
}

/// Disc-wall contacts; runs right after rebuildContacts, whose grid it reads.
void rebuildWallContacts(World& w, Real skin) {
  const ParticleStore& P = w.particles;
  WallContactStore next;
  const WallContactStore& old = w.wallContacts;
  std::size_t o = 0;
  auto key = [](std::uint32_t s, std::uint32_t p) { return (std::uint64_t(s) << 32) | p; };
  // Candidates from the cell grid the pair search just built: the particles
  // near each segment's box grown by the largest reach.
  std::vector<std::uint32_t> near;
  const Real grow = w.grid.maxRadius() + skin;
  for (std::uint32_t s = 0; s < w.segments.size(); ++s) {
    const SegmentRef& seg = w.segments[s];
    const Wall& wall = w.walls[seg.wall];
    const Vec2 a = wall.vertex(seg.first), b = wall.vertex(seg.first + 1);
    w.grid.particlesNear({std::min(a.x, b.x) - grow, std::min(a.y, b.y) - grow},
                         {std::max(a.x, b.x) + grow, std::max(a.y, b.y) + grow}, near);
    for (const std::uint32_t p : near) {
      Real t;
      const Vec2 c = closestOnSegment(a, b, P.pos[p], t);
      const Real reach = P.radius[p] + skin;
      if (lengthSq(P.pos[p] - c) >= reach * reach) continue;
      const auto k = key(s, p);
      while (o < old.size() && key(old.segment[o], old.particle[o]) < k) ++o;
      const bool carried = o < old.size() && key(old.segment[o], old.particle[o]) == k;
      next.segment.push_back(s);
      next.particle.push_back(p);
      next.shear.push_back(carried ? old.shear[o] : 0);
      const Real kn =
          contactNormalStiffness(wall.contact, P.radius[p], P.radius[p], w.settings.thickness);
      next.kn.push_back(kn);
      next.ks.push_back(kn / wall.contact.stiffnessRatio);
      next.mu.push_back(wall.contact.friction);
    }
  }
  w.wallContacts = std::move(next);
}

/// Total interaction count and the record offset of each group of interactions.
struct RecordLayout {
  std::size_t contacts = 0;
  std::array<std::size_t, std::tuple_size_v<BondStores>> bondOffset{};
  std::size_t walls = 0;
  std::size_t total = 0;
};

RecordLayout layoutOf(const World& w) {
  RecordLayout L;
  std::size_t off = w.contacts.size();
  std::size_t m = 0;
  forEachStore(w.bonds, [&](const auto& store) {
    L.bondOffset[m++] = off;
    off += store.size();
  });
  L.walls = off;
  L.total = off + w.wallContacts.size();
  return L;
}

/// CSR of the records touching each particle, in record order (which fixes the
/// order of the force sums).
void rebuildIncidence(World& w) {
  const RecordLayout L = layoutOf(w);
  const std::size_t n = w.particles.size();
  std::vector<std::uint32_t>& start = w.incidenceStart;
  start.assign(n + 1, 0);
  auto forEachEnd = [&](auto&& visit) {
    for (std::size_t c = 0; c < w.contacts.size(); ++c) {
      visit(w.contacts.pair[c].i, c, false);
      visit(w.contacts.pair[c].j, c, true);
    }
    std::size_t m = 0;
    forEachStore(w.bonds, [&](const auto& store) {
      const std::size_t off = L.bondOffset[m++];
      for (std::size_t b = 0; b < store.size(); ++b) {
        visit(store.i[b], off + b, false);
        visit(store.j[b], off + b, true);
      }
    });
    for (std::size_t c = 0; c < w.wallContacts.size(); ++c)
      visit(w.wallContacts.particle[c], L.walls + c, true);
  };
  forEachEnd([&](std::uint32_t p, std::size_t, bool) { ++start[p + 1]; });
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  w.incidence.resize(start[n]);
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  forEachEnd([&](std::uint32_t p, std::size_t r, bool isJ) {
    w.incidence[cursor[p]++] = static_cast<std::uint32_t>((r << 1) | (isJ ? 1u : 0u));
  });
  w.records.assign(L.total, ForceRecord{});
}

void rebuild(World& w) {
  if (w.settings.sortInterval > 0 && w.rebuildCount % w.settings.sortInterval == 0)
    sortAlongCurve(w);
  const Real skin = skinOf(w);
  rebuildContacts(w, skin);
  rebuildWallContacts(w, skin);
  rebuildIncidence(w);
  w.posAtRebuild = w.particles.pos;
  w.wallDispAtRebuild.resize(w.walls.size());
  for (std::size_t k = 0; k < w.walls.size(); ++k) w.wallDispAtRebuild[k] = w.walls[k].displacement;
  w.maxDispSq = 0;
  w.needsRebuild = false;
  ++w.rebuildCount;
  w.dtEstimate = estimateTimeStep(w);
  w.dt = w.settings.fixedTimeStep > 0 ? w.settings.fixedTimeStep
                                      : w.settings.timeStepSafety * w.dtEstimate;
  checkInvariants(w);
}

bool wallsMovedPastSkin(const World& w, Real skin) {
  Real wallMax = 0;
  for (std::size_t k = 0; k < w.walls.size(); ++k)
    wallMax = std::max(wallMax, length(w.walls[k].displacement - w.wallDispAtRebuild[k]));
  const Real particleMax = std::sqrt(w.maxDispSq);
  return 2 * particleMax > skin || particleMax + wallMax > skin;
}

/// The particle arrays a force stage reads and writes, as raw pointers copied
/// into each block's locals: the hot loops then keep them in registers
/// instead of reloading them through the World after every store.
struct ForceTarget {
  const Vec2* pos;
  const Vec2* vel;
  const Spin* spin;
  const Real* radius;
  Vec2* force;
  Spin* moment;
  ForceRecord* records;
  bool scatter;

  ForceTarget(World& w, bool scatterToParticles)
      : pos(w.particles.pos.data()),
        vel(w.particles.vel.data()),
        spin(w.particles.spin.data()),
        radius(w.particles.radius.data()),
        force(w.particles.force.data()),
        moment(w.particles.moment.data()),
        records(w.records.data()),
        scatter(scatterToParticles) {}

  ContactFrame frame(std::uint32_t i, std::uint32_t j, Real dt) const {
    return makeFrame(pos[i], pos[j], radius[i], radius[j], vel[i], vel[j], spin[i], spin[j], dt);
  }

  /// Deliver one interaction's force: on one thread straight onto the two
  /// particles, otherwise into its record for the ordered gather. Both add
  /// the contributions to each particle in record order: the same bits.
  void deliver(std::size_t r, std::uint32_t i, std::uint32_t j, const ContactFrame& f,
               const FrameForce& q) const {
    const ForceRecord rec{forceOnJ(f, q), momentOnI(f, q), momentOnJ(f, q)};
    if (!scatter) {
      records[r] = rec;
      return;
    }
    force[i] -= rec.fj;
    moment[i] += rec.mi;
    force[j] += rec.fj;
    moment[j] += rec.mj;
  }
  void clear(std::size_t r) const {
    if (!scatter) records[r] = {};
  }
};

/// Stage: linear contacts into records; returns the friction work of the step.
Real evaluateContacts(World& w, bool scatter) {
  ContactStore& C = w.contacts;
  const std::size_t blocks = blockCount(C.size(), kBlock);
  w.blockScratch.assign(std::max<std::size_t>(blocks, 1), 0);
  const Real dt = w.dt;
  const ForceTarget target(w, scatter);
  Real* partial = w.blockScratch.data();
  parallelForBlocks(C.size(), kBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    const ForceTarget t = target;
    const IndexPair* pair = C.pair.data();
    Real* shear = C.shear.data();
    const Real *kn = C.kn.data(), *ks = C.ks.data(), *mu = C.mu.data();
    Real friction = 0;
    for (std::size_t c = begin; c < end; ++c) {
      const auto [i, j] = pair[c];
      // Most candidates in a bonded solid or a loose packing do not overlap:
      // skip the frame (a sqrt and a division) for them.
      const Real reach = t.radius[i] + t.radius[j];
      if (lengthSq(t.pos[j] - t.pos[i]) >= reach * reach) {
        shear[c] = 0;
        t.clear(c);
        continue;
      }
      const ContactFrame f = t.frame(i, j, dt);
      const LinearSlipResult r = linearSlip(kn[c], ks[c], mu[c], f, shear[c]);
      friction += r.frictionWork;
      t.deliver(c, i, j, f, r.force);
    }
    partial[blk] = friction;
  });
  return sumBlocks(w.blockScratch, blocks);
}

struct BondStageTotals {
  Real dissipated = 0;
  bool events = false;
};

/// Stage: one bond model's loop into records.
template <class Store>
BondStageTotals evaluateBonds(World& w, Store& B, std::size_t offset, bool scatter) {
  using M = typename Store::Model;
  const std::size_t blocks = blockCount(B.size(), kBlock);
  std::vector<Real>& partial = w.blockScratch;
  partial.assign(2 * std::max<std::size_t>(blocks, 1), 0);
  const Real dt = w.dt;
  const ForceTarget target(w, scatter);
  Real* partialOut = partial.data();
  parallelForBlocks(B.size(), kBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    const ForceTarget t = target;
    const std::uint32_t* bi = B.i.data();
    const std::uint32_t* bj = B.j.data();
    const typename M::Coeffs* coeffs = B.coeffs.data();
    BondState* state = B.state.data();
    Real dissipated = 0, events = 0;
    // In runs of bonds: the frames first, in one vectorised loop over the
    // run (gathers, independent square roots and divisions), then the laws.
    FrameBatch<64> frames;
    for (std::size_t run = begin; run < end; run += frames.kSize) {
      const std::size_t count = std::min(end - run, frames.kSize);
      makeFrames(frames, count, bi + run, bj + run, t.pos, t.radius, t.vel, t.spin, dt);
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t b = run + k;
        BondState& s = state[b];
        if (s.status == BondStatus::Broken) {
          t.clear(offset + b);
          continue;
        }
        const ContactFrame f = frames.frame(k);
        const BondStepResult r = M::step(coeffs[b], f, s);
        dissipated += r.dissipated;
        if (r.broke || r.yielded) events += 1;
        t.deliver(offset + b, bi[b], bj[b], f, r.force);
      }
    }
    partialOut[2 * blk] = dissipated;
    partialOut[2 * blk + 1] = events;
  });
  BondStageTotals t;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    t.dissipated += partial[2 * blk];
    t.events = t.events || partial[2 * blk + 1] > 0;
  }
  return t;
}

}  // namespace

bool wallContactPoint(const World& w, std::size_t c, Vec2& xw) {
  const SegmentRef& seg = w.segments[w.wallContacts.segment[c]];
  const Wall& wall = w.walls[seg.wall];
  const Vec2 x = w.particles.pos[w.wallContacts.particle[c]];
  Real t;
  xw = closestOnSegment(wall.vertex(seg.first), wall.vertex(seg.first + 1), x, t);
  if (t >= 1 && seg.hasNext) return false;
  if (t <= 0 && seg.hasPrev) {
    Real tPrev;
    closestOnSegment(wall.vertex(seg.first - 1), wall.vertex(seg.first), x, tPrev);
    return tPrev >= 1;
  }
  return true;
}

namespace {

/// Stage: disc-wall contacts into records; returns the friction work. In
/// parallel over fixed blocks of contacts like the other force stages; each
/// block sums the forces on every wall, and the blocks' sums are added in
/// block order.
Real evaluateWallContacts(World& w, std::size_t offset, bool scatter) {
  const ParticleStore& P = w.particles;
  WallContactStore& C = w.wallContacts;
  const std::size_t walls = w.walls.size();
  const std::size_t stride = 3 * walls + 1;  // per block: force x, y, moment of each wall; friction
  const std::size_t blocks = blockCount(C.size(), kBlock);
  w.blockScratch.assign(stride * std::max<std::size_t>(blocks, 1), 0);
  Real* partial = w.blockScratch.data();
  parallelForBlocks(C.size(), kBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    Real* sums = partial + stride * blk;
    for (std::size_t c = begin; c < end; ++c) {
      const std::size_t k = w.segments[C.segment[c]].wall;
      const Wall& wall = w.walls[k];
      const std::uint32_t p = C.particle[c];
      Vec2 xw;
      if (!wallContactPoint(w, c, xw)) {
        C.shear[c] = 0;
        if (!scatter) w.records[offset + c] = {};
        continue;
      }
      const ContactFrame f =
          makeWallFrame(xw, wall.velocity, P.pos[p], P.radius[p], P.vel[p], P.spin[p], w.dt);
      const LinearSlipResult r = linearSlip(C.kn[c], C.ks[c], C.mu[c], f, C.shear[c]);
      sums[3 * walls] += r.frictionWork;
      const Vec2 fj = forceOnJ(f, r.force);
      const Spin mj = momentOnJ(f, r.force);
      if (scatter) {
        w.particles.force[p] += fj;
        w.particles.moment[p] += mj;
      } else {
        w.records[offset + c] = {fj, 0, mj};
      }
      sums[3 * k] -= fj.x;
      sums[3 * k + 1] -= fj.y;
      sums[3 * k + 2] += cross(xw - (wall.reference + wall.displacement), -fj);
    }
  });
  Real friction = 0;
  for (std::size_t k = 0; k < walls; ++k) {
    w.walls[k].force = {};
    w.walls[k].moment = 0;
  }
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const Real* sums = partial + stride * blk;
    for (std::size_t k = 0; k < walls; ++k) {
      w.walls[k].force += Vec2{sums[3 * k], sums[3 * k + 1]};
      w.walls[k].moment += sums[3 * k + 2];
    }
    friction += sums[3 * walls];
  }
  return friction;
}

/// A table-driven or servo wall's move over the step [t, t + dt] (unit: m).
Vec2 wallMove(const Wall& wall, Real t, Real dt) {
  if (!wall.servo.enabled) return tableDisplacement(wall.velocityTable, t, t + dt);
  const WallServo& s = wall.servo;
  const Real pressing = -dot(wall.force, s.direction);  // what the wall exerts along its direction
  const Real speed = std::clamp(s.gain * (s.target - pressing), -s.maxSpeed, s.maxSpeed);
  return (speed * dt) * s.direction;
}

/// Prescribed velocities that follow a table: the mean over the coming step,
/// so that the particles move by the table's integral.
void applyBoundaryMotions(World& w) {
  ParticleStore& P = w.particles;
  for (const BoundaryMotion& m : w.boundaryMotions) {
    const Vec2 v = (1 / w.dt) * tableDisplacement(m.table, w.time, w.time + w.dt);
    for (const std::uint32_t tag : m.tags) {
      const std::uint32_t p = P.indexOf(tag);
      if (m.fixVx) P.fixedVel[p].x = v.x;
      if (m.fixVy) P.fixedVel[p].y = v.y;
    }
  }
}

struct ParticleStageTotals {
  Real kinetic = 0, damping = 0, fixity = 0, body = 0, maxDispSq = 0;
  bool finite = true;
};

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

/// Stage: gather the records per particle, damp, integrate (leapfrog).
ParticleStageTotals integrateParticles(World& w, bool scatter) {
  ParticleStore& P = w.particles;
  const std::size_t n = P.size();
  const std::size_t blocks = blockCount(n, kBlock);
  constexpr int kFields = 6;
  w.blockScratch.assign(kFields * std::max<std::size_t>(blocks, 1), 0);
  const Real dt = w.dt, alpha = w.settings.localDamping, c = w.settings.viscousDamping;
  const Vec2 g = w.settings.gravity;
  const ForceRecord* rec = w.records.data();
  parallelForBlocks(n, kBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    if (!scatter) {
      // The ordered gather: each particle's records summed in record order,
      // the same sums the one-thread scatter builds.
      for (std::size_t p = begin; p < end; ++p) {
        Vec2 f{};
        Real m = 0;
        for (std::uint32_t k = w.incidenceStart[p]; k < w.incidenceStart[p + 1]; ++k) {
          const std::uint32_t e = w.incidence[k];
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
    advanceParticles(P, w.posAtRebuild.data(), begin, end, dt, alpha, c, g, sums);
    Real* out = &w.blockScratch[kFields * blk];
    out[0] = sums.kinetic;
    out[1] = sums.damping;
    out[2] = sums.fixity;
    out[3] = sums.body;
    out[4] = sums.maxDispSq;
    out[5] = sums.bad;
  });
  ParticleStageTotals t;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    const Real* in = &w.blockScratch[kFields * blk];
    t.kinetic += in[0];
    t.damping += in[1];
    t.fixity += in[2];
    t.body += in[3];
    t.maxDispSq = std::max(t.maxDispSq, in[4]);
    t.finite = t.finite && in[5] == 0;
  }
  return t;
}

}  // namespace

std::int32_t World::group(const std::string& name) {
  for (std::size_t g = 0; g < groupNames.size(); ++g)
    if (groupNames[g] == name) return static_cast<std::int32_t>(g);
  const auto old = groupCount();
  groupNames.push_back(name);
  // Grow the contact-law table, keeping the existing entries.
  std::vector<LinearContactParams> next(groupNames.size() * groupNames.size(),
                                        contactLaw.empty() ? LinearContactParams{} : contactLaw[0]);
  for (std::int32_t a = 0; a < old; ++a)
    for (std::int32_t b = 0; b < old; ++b)
      next[std::size_t(a) * groupNames.size() + std::size_t(b)] =
          contactLaw[std::size_t(a) * std::size_t(old) + std::size_t(b)];
  contactLaw = std::move(next);
  return old;
}

void World::setContactLaw(std::int32_t a, std::int32_t b, const LinearContactParams& p) {
  const auto n = std::size_t(groupCount());
  contactLaw[std::size_t(a) * n + std::size_t(b)] = p;
  contactLaw[std::size_t(b) * n + std::size_t(a)] = p;
}

void World::setContactLawAll(const LinearContactParams& p) {
  for (auto& law : contactLaw) law = p;
}

BondKindId World::bondKind(const std::string& name) {
  for (std::size_t k = 0; k < bondKindNames.size(); ++k)
    if (bondKindNames[k] == name) return static_cast<BondKindId>(k);
  bondKindNames.push_back(name);
  return static_cast<BondKindId>(bondKindNames.size() - 1);
}

namespace {

/// min sqrt(m/k) (and sqrt(I/k_rot)) over the particles for the current
/// interactions; infinite when nothing interacts.
Real stiffestRootMassOverStiffness(const World& w) {
  const ParticleStore& P = w.particles;
  const std::size_t n = P.size();
  std::vector<Real> k(n, 0), kRot(n, 0);
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real kc = w.contacts.kn[c] + w.contacts.ks[c];
    k[i] += kc;
    k[j] += kc;
    kRot[i] += w.contacts.ks[c] * P.radius[i] * P.radius[i];
    kRot[j] += w.contacts.ks[c] * P.radius[j] * P.radius[j];
  }
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b) {
      if (store.state[b].status == BondStatus::Broken) continue;
      const Real kb = M::stiffness(store.coeffs[b]);
      const Real kr = M::rotStiffness(store.coeffs[b]);
      const std::uint32_t i = store.i[b], j = store.j[b];
      k[i] += kb;
      k[j] += kb;
      // The shear spring acts at the contact point, about R from each centre.
      kRot[i] += kr + kb * P.radius[i] * P.radius[i];
      kRot[j] += kr + kb * P.radius[j] * P.radius[j];
    }
  });
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const std::uint32_t p = w.wallContacts.particle[c];
    k[p] += w.wallContacts.kn[c] + w.wallContacts.ks[c];
    kRot[p] += w.wallContacts.ks[c] * P.radius[p] * P.radius[p];
  }
  Real dt = std::numeric_limits<Real>::infinity();
  for (std::size_t p = 0; p < n; ++p) {
    if (k[p] > 0) dt = std::min(dt, std::sqrt(P.mass[p] / k[p]));
    if (kRot[p] > 0) dt = std::min(dt, std::sqrt(P.inertia[p] / kRot[p]));
  }
  return dt;
}

}  // namespace

Real criticalTimeStep(const World& w) { return 2 * stiffestRootMassOverStiffness(w); }

Real estimateTimeStep(const World& w) {
  Real dt = stiffestRootMassOverStiffness(w);
  if (!std::isfinite(dt)) {
    // No interaction yet: a free flight. Bound the step by the time to cross
    // a tenth of the smallest radius under gravity from rest for 1 s.
    dt = w.dt > 0 ? w.dt : 1e-6;
  }
  return dt;
}

void restoreDerived(World& w) {
  w.segments.clear();
  for (std::uint32_t k = 0; k < w.walls.size(); ++k)
    for (std::uint32_t v = 0; v < w.walls[k].segmentCount(); ++v)
      w.segments.push_back({k, v, v > 0, v + 1 < w.walls[k].segmentCount()});
  rebuildIncidence(w);
  countBonds(w);
  w.needsRebuild = false;
}

std::vector<std::string> initialize(World& w) {
  std::vector<std::string> problems;
  const WorldSettings& s = w.settings;
  if (!(s.thickness > 0)) problems.push_back("thickness must be > 0");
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
  w.segments.clear();
  for (std::uint32_t k = 0; k < w.walls.size(); ++k) {
    const Wall& wall = w.walls[k];
    if (wall.points.size() < 2)
      problems.push_back(fmt::format("wall '{}' needs at least 2 points", wall.name));
    for (auto& e : wall.contact.validate())
      problems.push_back(fmt::format("wall '{}': {}", wall.name, e));
    for (std::uint32_t v = 0; v < wall.segmentCount(); ++v)
      w.segments.push_back({k, v, v > 0, v + 1 < wall.segmentCount()});
  }
  if (!problems.empty()) return problems;
  w.needsRebuild = true;
  rebuild(w);
  // Above the critical step of the leapfrog the stiffest particle's
  // oscillation grows without bound: refused, not run.
  if (const Real limit = criticalTimeStep(w); s.fixedTimeStep > limit)
    problems.push_back(fmt::format(
        "world.time_step.fixed = {:.3e} s is above the stability limit {:.3e} s of the leapfrog "
        "(2 sqrt(m/k) of the stiffest particle); the stable estimate is {:.3e} s",
        s.fixedTimeStep, limit, w.dtEstimate));
  countBonds(w);
  resetEnergy(w);
  return problems;
}

namespace {

/// The box of the particles now, and its size (at least a disc diameter).
void setHome(World& w) {
  const ParticleStore& P = w.particles;
  World::HomeBox& h = w.home;
  h.set = true;
  if (P.size() == 0) return;
  h.lo = h.hi = P.pos[0];
  Real rMax = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (!std::isfinite(P.pos[p].x) || !std::isfinite(P.pos[p].y)) continue;
    h.lo = {std::min(h.lo.x, P.pos[p].x), std::min(h.lo.y, P.pos[p].y)};
    h.hi = {std::max(h.hi.x, P.pos[p].x), std::max(h.hi.y, P.pos[p].y)};
    rMax = std::max(rMax, P.radius[p]);
  }
  h.size = std::max({h.hi.x - h.lo.x, h.hi.y - h.lo.y, 2 * rMax});
}

/// Distance of x outside the home box (0 inside).
Real outsideHome(const World::HomeBox& h, Vec2 x) {
  const Real dx = std::max({h.lo.x - x.x, x.x - h.hi.x, Real(0)});
  const Real dy = std::max({h.lo.y - x.y, x.y - h.hi.y, Real(0)});
  return std::max(dx, dy);
}

/// The particle farthest outside the home box, and how far.
std::pair<std::size_t, Real> farthestFromHome(const World& w) {
  std::pair<std::size_t, Real> far{0, -1};
  for (std::size_t p = 0; p < w.particles.size(); ++p) {
    const Real d = outsideHome(w.home, w.particles.pos[p]);
    if (!(d <= far.second)) far = {p, d};  // a NaN distance wins
  }
  return far;
}

}  // namespace

std::uint32_t step(World& w) {
  std::uint32_t status = kStepOk;
  if (!w.home.set) setHome(w);
  StageClock clock(w.profile);
  if (w.needsRebuild || wallsMovedPastSkin(w, skinOf(w))) rebuild(w);
  clock.lap(Stage::Rebuild);
  if (w.settings.fixedTimeStep > 0 && w.settings.fixedTimeStep > w.dtEstimate) {
    status |= kStepDtAboveEstimate;
    // dtEstimate is min sqrt(m/k) after a rebuild with interactions (else the
    // step itself): twice it is the critical step.
    if (w.settings.fixedTimeStep > 2 * w.dtEstimate) status |= kStepDtUnstable;
  }

  const RecordLayout L = layoutOf(w);
  const bool scatter = omp_get_max_threads() == 1;
  if (scatter) {
    std::fill(w.particles.force.begin(), w.particles.force.end(), Vec2{});
    std::fill(w.particles.moment.begin(), w.particles.moment.end(), Spin{0});
  }
  Real friction = evaluateContacts(w, scatter);
  clock.lap(Stage::Contacts);
  BondStageTotals bondTotals;
  std::size_t m = 0;
  forEachStore(w.bonds, [&](auto& store) {
    const BondStageTotals t = evaluateBonds(w, store, L.bondOffset[m++], scatter);
    bondTotals.dissipated += t.dissipated;
    bondTotals.events = bondTotals.events || t.events;
  });
  clock.lap(Stage::Bonds);
  friction += evaluateWallContacts(w, L.walls, scatter);
  clock.lap(Stage::Walls);

  applyBoundaryMotions(w);
  const ParticleStageTotals pt = integrateParticles(w, scatter);
  clock.lap(Stage::Integrate);

  // Walls: work done on the particles over this step, then move.
  Real wallWork = 0;
  for (Wall& wall : w.walls) {
    if (wall.velocityTable.empty() && !wall.servo.enabled) {
      wallWork -= dot(wall.force, wall.velocity) * w.dt;
      wall.displacement += w.dt * wall.velocity;
      continue;
    }
    // A table or a servo: the move of this step, and the work of the force
    // the wall felt over exactly that move.
    const Vec2 move = wallMove(wall, w.time, w.dt);
    wallWork -= dot(wall.force, move);
    wall.displacement += move;
    wall.velocity = (1 / w.dt) * move;
  }

  EnergyLedger& E = w.energy;
  E.kinetic = pt.kinetic;
  E.damping += pt.damping;
  E.fixityWork += pt.fixity;
  E.bodyWork += pt.body;
  E.wallWork += wallWork;
  E.friction += friction;
  E.softening += bondTotals.dissipated;
  w.maxDispSq = pt.maxDispSq;

  // Serial pass: structural changes flagged by the parallel stages.
  if (bondTotals.events) {
    countBonds(w);
    w.needsRebuild = true;  // a broken bond's pair becomes an ordinary contact
  }

  clock.lap(Stage::Bookkeeping);
  w.time += w.dt;
  ++w.stepCount;
  if (!pt.finite) status |= kStepNaN;
  // A particle gone absurdly far (before the cell grid and the pictures see
  // it). Every particle is within skin/2 of where it was at the last check,
  // which ran whenever one had moved farther, as the next rebuild will.
  else if (2 * std::sqrt(w.maxDispSq) > skinOf(w) &&
           !(farthestFromHome(w).second <= kRunawayFactor * w.home.size))
    status |= kStepRunaway;
  const Real budget = std::abs(E.input()) + std::abs(E.initial);
  if (E.kinetic > w.settings.blowUpRatio * budget && E.kinetic > 0 && budget >= 0 &&
      w.stepCount > 1 && E.kinetic > 1e-300)
    status |= kStepEnergyBlowUp;
  return status;
}

std::uint32_t run(World& w, std::int64_t n) {
  std::uint32_t all = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t s = step(w);
    all |= s;
    if (s & kStepFailure) break;
  }
  return all;
}

void updateStrainEnergy(World& w) {
  const ParticleStore& P = w.particles;
  Real e = 0;
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
    e += linearStrainEnergy(w.contacts.kn[c], w.contacts.ks[c], overlap, w.contacts.shear[c]);
  }
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b)
      if (store.state[b].status != BondStatus::Broken)
        e += M::strainEnergy(store.coeffs[b], store.state[b]);
  });
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
    const std::uint32_t p = w.wallContacts.particle[c];
    Vec2 xw;
    if (!wallContactPoint(w, c, xw)) continue;
    e += linearStrainEnergy(w.wallContacts.kn[c], w.wallContacts.ks[c],
                            P.radius[p] - length(P.pos[p] - xw), w.wallContacts.shear[c]);
  }
  w.energy.strain = e;
}

void resetEnergy(World& w) {
  EnergyLedger& E = w.energy;
  updateStrainEnergy(w);
  const ParticleStore& P = w.particles;
  Real kin = 0;
  for (std::size_t p = 0; p < P.size(); ++p)
    kin += 0.5 * P.mass[p] * lengthSq(P.vel[p]) + 0.5 * P.inertia[p] * P.spin[p] * P.spin[p];
  const Real strain = E.strain;
  E = {};
  E.kinetic = kin;
  E.strain = strain;
  E.initial = kin + strain;
}

void countBonds(World& w) {
  auto& byKind = w.bondCounts.byKind;
  byKind.assign(std::max<std::size_t>(w.bondKindNames.size(), 1), {0, 0, 0});
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const std::size_t k = store.kind[b];
      if (k >= byKind.size()) byKind.resize(k + 1, {0, 0, 0});
      ++byKind[k][static_cast<int>(store.state[b].status)];
    }
  });
}

std::string describeStatus(const World& w, std::uint32_t status) {
  const ParticleStore& P = w.particles;
  std::size_t worst = 0;
  Real worstSpeed = -1;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real v = lengthSq(P.vel[p]);
    if (!std::isfinite(v) || !std::isfinite(P.pos[p].x) || !std::isfinite(P.pos[p].y)) {
      worst = p;
      break;
    }
    if (v > worstSpeed) {
      worstSpeed = v;
      worst = p;
    }
  }
  if ((status & kStepRunaway) && w.home.set) worst = farthestFromHome(w).first;
  std::string msg;
  if (status & kStepNaN) msg += "a position or velocity became NaN or infinite; ";
  if ((status & kStepRunaway) && w.home.set && worst < P.size())
    msg += fmt::format(
        "particle tag {} is {:.3g} m outside the specimen's starting box, more "
        "than {:g} times its size {:.3g} m; ",
        P.tag[worst], outsideHome(w.home, P.pos[worst]), kRunawayFactor, w.home.size);
  if (status & kStepEnergyBlowUp)
    msg += fmt::format("kinetic energy {:.3e} J exceeds {} x the work put in ({:.3e} J); ",
                       w.energy.kinetic, w.settings.blowUpRatio,
                       std::abs(w.energy.input()) + std::abs(w.energy.initial));
  if (status & kStepDtUnstable)
    msg += fmt::format(
        "the interactions stiffened: world.time_step.fixed = {:.3e} s is now above "
        "the stability limit {:.3e} s of the leapfrog at step {} (t = {:.6e} s); "
        "lower it or leave the step to the estimate",
        w.settings.fixedTimeStep, 2 * w.dtEstimate, w.stepCount, w.time);
  else if (status & kStepDtAboveEstimate)
    msg += fmt::format("the fixed time step {:.3e} s exceeds the stability estimate {:.3e} s; ",
                       w.settings.fixedTimeStep, w.dtEstimate);
  if (status & (kStepNaN | kStepEnergyBlowUp | kStepRunaway))
    msg += fmt::format(
        "the system blew up at step {} (t = {:.6e} s), worst particle tag {} at "
        "({:.4e}, {:.4e}) m. Reduce the time step (time_step.safety or "
        "time_step.fixed) or check stiffnesses and masses.",
        w.stepCount, w.time, P.tag[worst], P.pos[worst].x, P.pos[worst].y);
  return msg;
}

}  // namespace debond
