// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// World3: the sphere world. The same stores and stages as the disc world
// where they are dimension-independent (ParticleStoreT, CellGridT, the
// particle stage integrateParticles<D>, the bond stores, the energy ledger,
// the step status bits), with the 3D contact frame, the 3D laws and the
// facet walls where the geometry differs (DESIGN.md, "One engine, two
// dimensions"). On one thread every interaction adds its force straight
// onto its particles; on several it writes its own force record and the
// particles gather theirs in record order: the same sums in the same order,
// so the result is bitwise the same on any number of threads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bonds/bond_stores.h"
#include "collide/cell_grid.h"
#include "energy/energy_ledger.h"
#include "laws/contact_frame3.h"
#include "laws/linear_slip.h"
#include "particles/force_record.h"
#include "particles/particle_store.h"
#include "walls/wall3.h"
#include "walls/wall_geometry3.h"
#include "world/world.h"

namespace debond {

struct World3Settings {
  Vec3 gravity;               ///< body acceleration (unit: m/s^2)
  Real localDamping = 0;      ///< PFC local damping alpha, in [0, 1)
  Real viscousDamping = 0;    ///< F = -c m v (unit: 1/s), >= 0
  Real timeStepSafety = 0.5;  ///< dt = safety * min sqrt(m/k), in (0, 1]
  Real fixedTimeStep = 0;     ///< > 0: use this dt (unit: s)
  Real skin = 0;              ///< Verlet skin (unit: m); 0 = 0.4 R_min
  Real blowUpRatio = 10;      ///< kinetic energy above ratio * (energy put in) is a blow-up
};

/// Sphere-sphere contact candidates, sorted by (i, j), with their history:
/// the shear force and the normal of the last step it was carried from.
struct ContactStore3 {
  std::vector<IndexPair> pair;
  std::vector<Vec3> shear;   ///< persistent shear force (unit: N)
  std::vector<Vec3> normal;  ///< normal of the last step (zero: no history yet)
  std::vector<Real> kn, ks, mu;
  std::size_t size() const { return pair.size(); }
};

/// Sphere-facet contact candidates, sorted by (wall, facet, sphere).
struct WallContactStore3 {
  std::vector<WallCandidate3> candidate;
  std::vector<Vec3> shear;
  std::vector<Vec3> normal;
  std::vector<Real> kn, ks, mu;
  std::size_t size() const { return candidate.size(); }
};

struct World3 {
  World3Settings settings;
  ParticleStore3 particles;
  std::vector<std::string> groupNames;          ///< group id -> name
  std::vector<LinearContactParams> contactLaw;  ///< [groupA * groupCount + groupB]
  std::vector<Wall3> walls;
  BondStores3 bonds;
  std::vector<std::string> bondKindNames;
  ContactStore3 contacts;
  WallContactStore3 wallContacts;
  EnergyLedger energy;
  BondCounts bondCounts;

  Real time = 0;
  std::int64_t stepCount = 0;
  Real dt = 0;
  Real dtEstimate = 0;

  // Bookkeeping of the neighbour lists (not physics state).
  bool needsRebuild = true;
  std::int64_t rebuildCount = 0;
  std::vector<Vec3> posAtRebuild;
  std::vector<Vec3> wallDispAtRebuild;
  CellGrid3 grid;
  std::vector<ForceRecord3> records;          ///< all interactions of the step
  std::vector<std::uint32_t> incidenceStart;  ///< CSR: records touching particle p
  std::vector<std::uint32_t> incidence;       ///< (record << 1) | isJ
  std::vector<std::uint32_t> nearScratch;
  std::vector<Real> blockScratch;
  std::vector<Vec3> wallPointScratch;  ///< contact point of each wall candidate (several threads)
  // Scratch of the rebuild (kept for their capacity: no allocation once grown).
  ContactStore3 contactsSpare;
  WallContactStore3 wallContactsSpare;
  std::vector<std::uint32_t> cursorScratch;
  std::vector<Real> stiffnessScratch, rotStiffnessScratch;
  std::vector<IndexPair> handBack;  ///< pairs of bonds that broke, back to the contact list
  Real maxDispSq = 0;

  std::int32_t groupCount() const { return static_cast<std::int32_t>(groupNames.size()); }
  /// Find or add a group by name; returns its id.
  std::int32_t group(const std::string& name);
  /// Set the linear contact law between two groups (symmetric).
  void setContactLaw(std::int32_t a, std::int32_t b, const LinearContactParams& p);
  /// Set the same contact law for every group pair.
  void setContactLawAll(const LinearContactParams& p);
  /// Find or add a bond kind label by name.
  BondKindId bondKind(const std::string& name);

  /// Install a bond of the 3D model M between particle tags ti and tj.
  template <class M>
  void addBond(std::uint32_t ti, std::uint32_t tj, const typename M::Params& p, BondKindId kind) {
    const std::uint32_t i = particles.indexOf(ti), j = particles.indexOf(tj);
    std::get<BondStore<M, BondState3>>(bonds).add(
        ti, tj, i, j, M::derive(p, particles.radius[i], particles.radius[j]), kind);
    needsRebuild = true;
  }
};

/// Checks, first neighbour list, dt, energy ledger. Returns the problems.
std::vector<std::string> initialize(World3& w);

/// After loading a saved world: rebuild what is derived from the stored
/// state (the force-record layout, bond counts) without touching the
/// neighbour lists, so the run continues bit for bit.
void restoreDerived(World3& w);

/// Advance one time step. Returns StepStatus bits.
std::uint32_t step(World3& w);

/// Run n steps; stops early on a failure bit and returns the bits.
std::uint32_t run(World3& w, std::int64_t n);

/// Refresh w.energy.strain from the current springs and bonds.
void updateStrainEnergy(World3& w);

/// Start the ledger: zero the cumulative terms and store the current energy.
void resetEnergy(World3& w);

/// Recount bonds by kind and status into w.bondCounts.
void countBonds(World3& w);

/// Stability estimate min sqrt(m/k) over the particles (translation and
/// rotation) for the current interactions (unit: s).
Real estimateTimeStep(const World3& w);

}  // namespace debond
