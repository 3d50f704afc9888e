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

#include "bonds/bond_stage.h"
#include "collide/contact_stage.h"
#include "core/parallel.h"
#include "particles/integrate.h"
#include "walls/wall_stage.h"
#include "world/broken_pairs.h"
#include "world/invariants.h"
#include "world/world_shared.h"
#include "world/world_tables.h"

namespace debond {

namespace {

Real minRadius(const ParticleStore& p) {
  Real r = std::numeric_limits<Real>::infinity();
  for (Real x : p.radius) r = std::min(r, x);
  return r;
}

Real skinOf(const World& w) {
  if (w.settings.skin > 0) return w.settings.skin;
  return w.particles.size() ? 0.4 * minRadius(w.particles) : 0;
}

ContactLawTable lawTableOf(const World& w) { return {w.contactLaw, std::size_t(w.groupCount())}; }

// The dimension-free bookkeeping (layout, incidence, time step, hand-back).
using namespace shared;

/// The pairs of broken contact-replacing bonds back to the contact list
/// (world/world_shared.h), each a fresh disc contact of its groups' law.
void handBackBrokenPairs(World& w) {
  const ParticleStore& P = w.particles;
  const ContactLawTable lawFor = lawTableOf(w);
  ContactStore& C = w.contacts;
  shared::handBackBrokenPairs(w, skinOf(w), [&](std::size_t to, IndexPair p) {
    const LinearContactParams& law = lawFor(P.group[p.i], P.group[p.j]);
    C.shear[to] = 0;
    C.kn[to] = contactNormalStiffness(law, P.radius[p.i], P.radius[p.j], w.settings.thickness);
    C.ks[to] = C.kn[to] / law.stiffnessRatio;
    C.mu[to] = law.friction;
  });
}

void rebuild(World& w) {
  if (w.settings.sortInterval > 0 && w.rebuildCount % w.settings.sortInterval == 0)
    sortAlongCurve(w);
  const Real skin = skinOf(w);
  rebuildContacts(w.contacts, w.grid, w.particles, replacingBondPairs(w), lawTableOf(w),
                  w.settings.thickness, skin, w.energy.contactFormation);
  rebuildWallContacts(w.wallContacts, w.grid, w.particles, w.walls, w.segments,
                      w.settings.thickness, skin);
  reserveForHandBack(w);
  rebuildIncidence(w);
  w.posAtRebuild = w.particles.pos;
  w.wallDispAtRebuild.resize(w.walls.size());
  for (std::size_t k = 0; k < w.walls.size(); ++k) w.wallDispAtRebuild[k] = w.walls[k].displacement;
  w.maxDispSq = 0;
  w.needsRebuild = false;
  ++w.rebuildCount;
  reestimateTimeStep(w);
  checkInvariants(w);
}

bool wallsMovedPastSkin(const World& w, Real skin) {
  Real wallMax = 0;
  for (std::size_t k = 0; k < w.walls.size(); ++k)
    wallMax = std::max(wallMax, length(w.walls[k].displacement - w.wallDispAtRebuild[k]));
  const Real particleMax = std::sqrt(w.maxDispSq);
  return 2 * particleMax > skin || particleMax + wallMax > skin;
}

}  // namespace

bool wallContactPoint(const World& w, std::size_t c, Vec2& xw) {
  return wallContactPoint(w.walls, w.segments, w.wallContacts, w.particles.pos, c, xw);
}

namespace {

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

}  // namespace

std::int32_t World::group(const std::string& name) { return findOrAddGroup(*this, name); }

void World::setContactLaw(std::int32_t a, std::int32_t b, const LinearContactParams& p) {
  setGroupContactLaw(*this, a, b, p);
}

void World::setContactLawAll(const LinearContactParams& p) {
  for (auto& law : contactLaw) law = p;
}

BondKindId World::bondKind(const std::string& name) { return findOrAddBondKind(*this, name); }

Real criticalTimeStep(const World& w) {
  std::vector<Real> k, kRot;
  return 2 * stiffestRootMassOverStiffness(w, k, kRot);
}

Real estimateTimeStep(const World& w) {
  std::vector<Real> k, kRot;
  return estimateTimeStepInto(w, k, kRot);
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

  const auto L = layoutOf(w);
  const bool scatter = omp_get_max_threads() == 1;
  if (scatter) {
    std::fill(w.particles.force.begin(), w.particles.force.end(), Vec2{});
    std::fill(w.particles.moment.begin(), w.particles.moment.end(), Spin{0});
  }
  const ForceTarget target(w.particles, w.records.data(), scatter);
  Real friction = evaluateContacts(w.contacts, target, w.dt, w.blockScratch);
  clock.lap(Stage::Contacts);
  BondStageTotals bondTotals;
  std::size_t m = 0;
  forEachStore(w.bonds, [&](auto& store) {
    const BondStageTotals t = evaluateBonds(store, target, L.bondOffset[m++], w.dt, w.blockScratch);
    bondTotals.dissipated += t.dissipated;
    bondTotals.events = bondTotals.events || t.events;
  });
  clock.lap(Stage::Bonds);
  friction += evaluateWallContacts(w.wallContacts, w.particles, w.walls, w.segments, w.dt,
                                   w.records.data() + L.walls, scatter, w.blockScratch);
  clock.lap(Stage::Walls);

  applyBoundaryMotions(w);
  const IntegrationSettings integration{w.dt, w.settings.localDamping, w.settings.viscousDamping,
                                        w.settings.gravity, w.posAtRebuild.data()};
  const ForceGather gather =
      scatter ? ForceGather{}
              : ForceGather{w.records.data(), w.incidenceStart.data(), w.incidence.data()};
  const ParticleStageTotals pt =
      integrateParticles(w.particles, integration, gather, w.blockScratch);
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
    const std::uint64_t brokenBefore = w.bondCounts.total(BondStatus::Broken);
    countBonds(w);
    // A broken bond's pair becomes an ordinary contact, in place.
    if (w.bondCounts.total(BondStatus::Broken) != brokenBefore) handBackBrokenPairs(w);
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

void countBonds(World& w) { countBondsByKind(w); }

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
