// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The World: an aggregate of stores (particles, contacts, bonds, walls,
// energy ledger) and the one function that advances it, `step`. The stages
// live in the folders of the stores they work on (collide/, bonds/, walls/,
// particles/) and take only those stores; world.cpp strings them together. No file I/O, no
// formatting in the step: runtime trouble comes back as status bits.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "bonds/bond_store.h"
#include "bonds/bond_stores.h"
#include "collide/cell_grid.h"
#include "collide/contact_store.h"
#include "energy/energy_ledger.h"
#include "laws/linear_slip.h"
#include "particles/force_record.h"
#include "particles/particle_store.h"
#include "walls/wall.h"
#include "walls/wall_contact_store.h"

namespace debond {

struct WorldSettings {
  Real thickness = 1;         ///< out-of-plane thickness t (unit: m), > 0
  Vec2 gravity;               ///< body acceleration (unit: m/s^2)
  Real localDamping = 0;      ///< PFC local damping alpha, in [0, 1)
  Real viscousDamping = 0;    ///< mass-proportional rate c: F = -c m v (unit: 1/s), >= 0
  Real timeStepSafety = 0.5;  ///< dt = safety * min sqrt(m/k), in (0, 1]
  Real fixedTimeStep =
      0;          ///< > 0: use this dt (unit: s); warns above the estimate, fails above 2x it
  Real skin = 0;  ///< Verlet skin (unit: m); 0 = 0.4 R_min
  Real blowUpRatio = 10;  ///< kinetic energy above ratio * (energy put in) is a blow-up
  /// Re-sort the particles along a Hilbert curve (and the bonds and contacts
  /// by their first particle) every this many neighbour rebuilds, the first
  /// one included; 0 = never. Indices change, tags stay.
  std::int64_t sortInterval = 0;
};

/// Status bits returned by World::step.
enum StepStatus : std::uint32_t {
  kStepOk = 0,
  kStepNaN = 1u << 0,              ///< a position or velocity is not finite
  kStepEnergyBlowUp = 1u << 1,     ///< kinetic energy grows far beyond the work put in
  kStepDtAboveEstimate = 1u << 2,  ///< fixed dt exceeds the stability estimate (warning)
  kStepDtUnstable = 1u << 3,       ///< fixed dt exceeds the critical step 2 sqrt(m/k) (failure)
  kStepRunaway = 1u << 4,          ///< a particle is absurdly far from the specimen (blow-up)
};

/// The bits that end a run.
inline constexpr std::uint32_t kStepFailure =
    kStepNaN | kStepEnergyBlowUp | kStepDtUnstable | kStepRunaway;

/// A particle farther than this many times the specimen's size from the box
/// the particles filled at the first step is a blow-up (kStepRunaway).
inline constexpr Real kRunawayFactor = 1e6;

/// Counts of bonds by state, per bond kind label.
struct BondCounts {
  std::vector<std::array<std::uint64_t, 3>> byKind;  ///< [kind][status]
  std::uint64_t total(BondStatus s) const {
    std::uint64_t n = 0;
    for (const auto& k : byKind) n += k[static_cast<int>(s)];
    return n;
  }
};

/// The stages of a step, for the built-in profile (`debond --profile`).
enum class Stage : int { Rebuild, Contacts, Bonds, Walls, Integrate, Bookkeeping, Count };
inline constexpr const char* kStageNames[] = {
    "neighbour rebuild", "contacts",           "bonds",
    "wall contacts",     "gather + integrate", "walls, energy, events"};

/// Wall time per stage, summed over steps; off unless `enabled`.
struct StageProfile {
  bool enabled = false;
  std::array<double, static_cast<int>(Stage::Count)> seconds{};
};

/// Laps of one step into a StageProfile (does nothing when disabled).
class StageClock {
 public:
  explicit StageClock(StageProfile& p) : m_profile(p) {
    if (p.enabled) m_last = std::chrono::steady_clock::now();
  }
  void lap(Stage s) {
    if (!m_profile.enabled) return;
    const auto now = std::chrono::steady_clock::now();
    m_profile.seconds[static_cast<int>(s)] += std::chrono::duration<double>(now - m_last).count();
    m_last = now;
  }

 private:
  StageProfile& m_profile;
  std::chrono::steady_clock::time_point m_last;
};

struct World {
  WorldSettings settings;
  ParticleStore particles;
  std::vector<std::string> groupNames;          ///< group id -> name
  std::vector<LinearContactParams> contactLaw;  ///< [groupA * groupCount + groupB]
  std::vector<Wall> walls;
  std::vector<BoundaryMotion> boundaryMotions;  ///< boundaries driven by a velocity table
  BondStores bonds;
  std::vector<std::string> bondKindNames;  ///< kind label -> name (e.g. "interface")
  ContactStore contacts;
  WallContactStore wallContacts;
  EnergyLedger energy;
  BondCounts bondCounts;

  Real time = 0;
  std::int64_t stepCount = 0;
  Real dt = 0;
  Real dtEstimate = 0;

  StageProfile profile;

  // Bookkeeping of the neighbour lists (not physics state).
  bool needsRebuild = true;
  std::int64_t rebuildCount = 0;
  std::vector<Vec2> posAtRebuild;
  std::vector<Vec2> wallDispAtRebuild;
  std::vector<SegmentRef> segments;
  CellGrid grid;
  std::vector<ForceRecord> records;           ///< all interactions of the step
  std::vector<std::uint32_t> incidenceStart;  ///< CSR: records touching particle p
  std::vector<std::uint32_t> incidence;       ///< (record << 1) | isJ
  std::vector<Real> blockScratch;
  // Scratch kept for its capacity (no allocation in the step once grown).
  std::vector<std::uint32_t> cursorScratch;
  std::vector<Real> stiffnessScratch, rotStiffnessScratch;
  std::vector<IndexPair> handBack;  ///< pairs of bonds that broke, back to the contact list
  Real maxDispSq = 0;
  /// Box of the particles at the first step of this process (derived, not
  /// saved): the reference of the runaway check.
  struct HomeBox {
    Vec2 lo, hi;
    Real size = 0;
    bool set = false;
  } home;

  std::int32_t groupCount() const { return static_cast<std::int32_t>(groupNames.size()); }
  /// Find or add a group by name; returns its id.
  std::int32_t group(const std::string& name);
  /// Set the linear contact law between two groups (symmetric).
  void setContactLaw(std::int32_t a, std::int32_t b, const LinearContactParams& p);
  /// Set the same contact law for every group pair.
  void setContactLawAll(const LinearContactParams& p);
  /// Find or add a bond kind label by name.
  BondKindId bondKind(const std::string& name);
};

/// Prepare a world built by hand: checks, first neighbour list, dt. Returns
/// a list of problems (empty when fine).
std::vector<std::string> initialize(World& w);

/// After loading a saved world: rebuild what is derived from the stored
/// state (wall segments, the force-record layout, bond counts) without
/// touching the neighbour lists, so the run continues bit for bit.
void restoreDerived(World& w);

/// Advance one time step. Returns StepStatus bits.
std::uint32_t step(World& w);

/// Run n steps; stops early on an error bit and returns the bits.
std::uint32_t run(World& w, std::int64_t n);

/// Refresh w.energy.strain from the current springs and bonds.
void updateStrainEnergy(World& w);

/// Start the ledger: zero the cumulative terms and store the current energy.
void resetEnergy(World& w);

/// Recount bonds by kind and status into w.bondCounts.
void countBonds(World& w);

/// Human-readable explanation of error bits (names the step and particle).
std::string describeStatus(const World& w, std::uint32_t status);

/// Re-sort the particles along a Hilbert curve through their bounding box,
/// with the bonds, contacts and wall contacts renumbered and re-sorted so that
/// the interaction loops walk memory in order. Tags are unchanged; the
/// neighbour lists stay valid (the next rebuild merges as usual).
void sortAlongCurve(World& w);

/// How scattered the particle order is: the median over the bonds and the
/// contact candidates of |i - j| / n (0 for no pair). About 1/3 for a random
/// order; a packing built row by row or along a curve is far below 1/16.
Real orderScatter(const World& w);

/// Wall point that disc-wall contact c acts at, or false when the contact is
/// left to the neighbouring segment: a contact at a shared polyline vertex is
/// evaluated once, and not at all when the disc already touches the face of
/// the neighbouring segment.
bool wallContactPoint(const World& w, std::size_t c, Vec2& xw);

/// Stability estimate of the time step for the current interactions (unit: s):
/// min sqrt(m/k) over the particles (translation and rotation).
Real estimateTimeStep(const World& w);

/// Critical step of the leapfrog for the current interactions, 2 min sqrt(m/k)
/// (unit: s); infinite when nothing interacts.
Real criticalTimeStep(const World& w);

}  // namespace debond
