// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bookkeeping of the step that is the same for the disc world and the
// sphere world, written once on the world type: the exclusion list of the
// bonded pairs whose bond replaces the contact, the force-record layout and
// the incidence list, the time-step estimate from the stiffness sums, and
// the hand-back of the pairs of broken bonds to the contact list. Included
// by world/world.cpp and world/world3.cpp only; the dimension's own parts
// (the contact store's columns, the wall contact's particle, a fresh
// contact's law) come in through the small overloads and callbacks below.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <type_traits>
#include <vector>

#include "collide/contact_store.h"
#include "world/broken_pairs.h"
#include "world/world.h"
#include "world/world3.h"

namespace debond::shared {

/// The particle of wall contact c.
inline std::uint32_t wallParticle(const WallContactStore& s, std::size_t c) {
  return s.particle[c];
}
inline std::uint32_t wallParticle(const WallContactStore3& s, std::size_t c) {
  return s.candidate[c].sphere;
}

/// Every column of a contact store, visited with the same operation.
template <class F>
void forEachColumn(ContactStore& C, F&& f) {
  f(C.pair);
  f(C.shear);
  for (auto* v : {&C.kn, &C.ks, &C.mu}) f(*v);
}
template <class F>
void forEachColumn(ContactStore3& C, F&& f) {
  f(C.pair);
  f(C.shear);
  f(C.normal);
  for (auto* v : {&C.kn, &C.ks, &C.mu}) f(*v);
}

/// Exclusion list of the pairs whose intact bond replaces the linear contact.
template <class W>
ExclusionList replacingBondPairs(const W& w) {
  ExclusionList ex;
  std::vector<IndexPair> pairs;
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    if constexpr (M::kReplacesContact)
      for (std::size_t b = 0; b < store.size(); ++b)
        if (store.state[b].status != BondStatus::Broken)
          pairs.push_back({std::min(store.i[b], store.j[b]), std::max(store.i[b], store.j[b])});
  });
  if (pairs.empty()) return ex;
  const std::size_t n = w.particles.size();
  ex.start.assign(n + 1, 0);
  for (auto p : pairs) ++ex.start[p.i + 1];
  for (std::size_t k = 0; k < n; ++k) ex.start[k + 1] += ex.start[k];
  ex.partner.resize(pairs.size());
  std::vector<std::uint32_t> cursor(ex.start.begin(), ex.start.end() - 1);
  for (auto p : pairs) ex.partner[cursor[p.i]++] = p.j;
  return ex;
}

/// The record offset of each group of interactions: contacts from 0, then
/// each bond store, then the wall contacts; `total` records in all.
template <class W>
struct RecordLayout {
  std::array<std::size_t, std::tuple_size_v<decltype(W::bonds)>> bondOffset{};
  std::size_t walls = 0, total = 0;
};

template <class W>
RecordLayout<W> layoutOf(const W& w) {
  RecordLayout<W> L;
  std::size_t off = w.contacts.size(), m = 0;
  forEachStore(w.bonds, [&](const auto& store) {
    L.bondOffset[m++] = off;
    off += store.size();
  });
  L.walls = off;
  L.total = off + w.wallContacts.size();
  return L;
}

/// CSR of the records touching each particle, in record order (which fixes
/// the order of the force sums), and the records themselves, zeroed.
template <class W>
void rebuildIncidence(W& w) {
  const RecordLayout<W> L = layoutOf(w);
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
      visit(wallParticle(w.wallContacts, c), L.walls + c, true);
  };
  forEachEnd([&](std::uint32_t p, std::size_t, bool) { ++start[p + 1]; });
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  w.incidence.resize(start[n]);
  std::vector<std::uint32_t>& cursor = w.cursorScratch;
  cursor.assign(start.begin(), start.end() - 1);
  forEachEnd([&](std::uint32_t p, std::size_t r, bool isJ) {
    w.incidence[cursor[p]++] = static_cast<std::uint32_t>((r << 1) | (isJ ? 1u : 0u));
  });
  w.records.assign(L.total, typename decltype(w.records)::value_type{});
}

/// min sqrt(m/k) (and sqrt(I/k_rot)) over the particles for the current
/// interactions, with the per-particle stiffness sums in `k` and `kRot`
/// (scratch: no allocation once they have grown); infinite when nothing
/// interacts.
template <class W>
Real stiffestRootMassOverStiffness(const W& w, std::vector<Real>& k, std::vector<Real>& kRot) {
  const auto& P = w.particles;
  const std::size_t n = P.size();
  k.assign(n, 0);
  kRot.assign(n, 0);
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
    const std::uint32_t p = wallParticle(w.wallContacts, c);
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

/// The stable-step estimate; with nothing interacting yet (a free flight)
/// the step so far, or 1 us.
template <class W>
Real estimateTimeStepInto(const W& w, std::vector<Real>& k, std::vector<Real>& kRot) {
  const Real dt = stiffestRootMassOverStiffness(w, k, kRot);
  if (std::isfinite(dt)) return dt;
  return w.dt > 0 ? w.dt : 1e-6;
}

template <class W>
void reestimateTimeStep(W& w) {
  w.dtEstimate = estimateTimeStepInto(w, w.stiffnessScratch, w.rotStiffnessScratch);
  w.dt = w.settings.fixedTimeStep > 0 ? w.settings.fixedTimeStep
                                      : w.settings.timeStepSafety * w.dtEstimate;
}

/// Room for every pair that a breaking bond can hand back before the next
/// rebuild, so that handing back allocates nothing.
template <class W>
void reserveForHandBack(W& w) {
  const std::size_t extra = intactReplacingBonds(w);
  if (extra == 0) return;
  const std::size_t cap = w.contacts.size() + extra;
  forEachColumn(w.contacts, [&](auto& column) { column.reserve(cap); });
  w.handBack.reserve(extra);
  std::size_t records = cap + w.wallContacts.size();
  forEachStore(w.bonds, [&](const auto& store) { records += store.size(); });
  w.records.reserve(records);
  w.incidence.reserve(2 * records);
}

/// The serial pass after a bond broke: the pairs of contact-replacing bonds
/// that broke become ordinary contacts now (fresh, as the next rebuild would
/// have made them, DESIGN.md "The step"), and the time step follows the
/// changed stiffnesses. No neighbour rebuild. `fresh(c, pair)` writes a
/// fresh contact into row c (its law's coefficients, no history).
template <class W, class Fresh>
void handBackBrokenPairs(W& w, Real skin, Fresh&& fresh) {
  pairsToHandBack(w, skin, w.handBack);
  if (!w.handBack.empty()) {
    auto& C = w.contacts;
    const std::size_t old = C.size(), total = old + w.handBack.size();
    forEachColumn(C, [&](auto& column) { column.resize(total); });
    mergeSortedFromBack(
        old, w.handBack, [&](std::size_t c) { return C.pair[c]; },
        [&](std::size_t from, std::size_t to) {
          forEachColumn(C, [&](auto& column) { column[to] = column[from]; });
        },
        [&](std::size_t to, IndexPair p) {
          C.pair[to] = p;
          fresh(to, p);
        });
    // Spring energy of a pair that comes back overlapping (as the rebuild
    // books it), in list order.
    const auto& P = w.particles;
    for (const IndexPair p : w.handBack) {
      const std::size_t c = std::size_t(
          std::lower_bound(C.pair.begin(), C.pair.end(), p,
                           [](IndexPair a, IndexPair b) { return pairKey(a) < pairKey(b); }) -
          C.pair.begin());
      const Real overlap = P.radius[p.i] + P.radius[p.j] - length(P.pos[p.j] - P.pos[p.i]);
      if (overlap > 0) w.energy.contactFormation += 0.5 * C.kn[c] * overlap * overlap;
    }
    rebuildIncidence(w);
  }
  reestimateTimeStep(w);
}

}  // namespace debond::shared
