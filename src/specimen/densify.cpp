// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The densification stage of packing.h: insertion of extra discs into the
// largest holes of the front packing, then radius growth in small steps, each
// followed by a FIRE minimisation (Bitzek et al. 2006) of the harmonic overlap
// energy (disc-disc and disc-boundary) under a faint body force that pushes
// the discs away from the boundary; thermal agitation near jamming; removal
// of discs where the growth jams before the nominal radii; and the settling
// of loose discs. Neighbours come from findContacts (groups.h) with a Verlet
// skin; the boundary term is linearised between exact evaluations.
#include "specimen/densify.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "specimen/groups.h"
#include "specimen/packing_support.h"

namespace debond {

namespace {

using packing_detail::DiscGrid;
using packing_detail::Rng;

constexpr Real kFar = 1e300;

// FIRE in units where the contact stiffness and every mass are 1: a disc with
// six overlapping neighbours has omega^2 <= 12, so the leapfrog is stable for
// dt < 2 / sqrt(12) = 0.58.
constexpr Real kDtStart = 0.05;
constexpr Real kDtMax = 0.35;
constexpr int kFireMinSteps = 5;
constexpr Real kFireGrow = 1.1;
constexpr Real kFireShrink = 0.5;
constexpr Real kAlphaStart = 0.1;
constexpr Real kAlphaShrink = 0.99;
// A minimisation has jammed when its energy fell by less than 0.5 % over the
// last 200 steps, or after kMaxRelax steps (kRetryRelax after a swap sweep).
constexpr std::size_t kStallWindow = 200;
constexpr Real kStallRatio = 0.995;
constexpr std::size_t kMaxRelax = 5000;
constexpr std::size_t kRetryRelax = 2000;

// The growth: start at packing fraction 0.78 and grow the radius scale in
// steps of 0.001, each minimised until no overlap exceeds kStageTolerance
// (r_i + r_j). The last step goes to 1 + kMargin; the nominal radii, a factor
// 1 + kMargin smaller, are then free of overlaps, and discs that touched keep
// gaps below kMargin (r_i + r_j) <= 6e-4 r_min, inside the contact tolerance
// of 1e-3 r_min.
constexpr Real kStartFraction = 0.78;
constexpr Real kStep = 0.001;
constexpr Real kStageTolerance = 1e-4;
constexpr Real kMargin = 2e-4;
// During the growth a faint body force g = kLoad kMargin r_min^2 / depth
// (depth: the largest distance of a disc from the boundary) pushes every disc
// away from the nearest boundary: the packing consolidates as it grows and
// the free area drifts out to the boundary. The overlaps it causes, about
// g depth / (2 r) per contact at the deepest point, stay below kStageTolerance.
constexpr Real kLoad = 0.5;
// Near jamming (a step needs more than kShakeAfter FIRE steps, or jams) the
// packing is agitated: kShakeSteps steps of undamped dynamics from speeds of
// kShakeSpeed r_min per unit time (kinetic energy comparable to overlaps of
// 2 % r_min), then minimised again; while it stays jammed, up to kSwapRounds
// sweeps of radius swaps, each followed by a minimisation.
constexpr std::size_t kShakeAfter = 200;
constexpr std::size_t kShakeSteps = 2000;
constexpr Real kShakeSpeed = 0.02;
constexpr Real kDtShake = 0.2;
constexpr int kSwapRounds = 10;
// When the packing jams before the nominal radii, discs are removed from the
// last unjammed packing where it jammed, and the growth goes on; at most
// kMaxRemovals times. See densify().
constexpr int kMaxRemovals = 8;
// At the nominal radii the discs are pressed together by a body force on
// those within kBand r_max of the boundary (a pressure on the bulk like the
// deepest pressure of the growth load, uniform and isotropic), for
// kMaxBalance steps or until every disc is balanced to kBalance of it: the
// gaps left below jamming close, and the free area gathers at the boundary.
constexpr Real kBand = 3;
// The press (see press()): contractions of kPressStart linear strain at
// first, grown by kPressGrow after each that relaxes and halved after each
// that jams, until below kPressEnd, at most kPressRounds tries.
constexpr Real kPressStart = 1e-3;
constexpr Real kPressGrow = 1.5;
constexpr Real kPressEnd = 1e-4;
constexpr int kPressRounds = 24;
constexpr std::size_t kPressRelax = 1500;
constexpr Real kBalance = 0.01;
constexpr std::size_t kMaxBalance = 5000;

class Densifier {
 public:
  Densifier(const Region& region, const PackingParams& params, std::vector<Vec2> pos,
            std::vector<Real> radius)
      : m_region(region),
        m_rMin(params.sizes.minRadius()),
        m_rMax(params.sizes.maxRadius()),
        m_skin(0.3 * params.sizes.minRadius()),
        m_pos(std::move(pos)),
        m_nominal(std::move(radius)) {
    m_vel.assign(m_pos.size(), Vec2{});
    m_force.assign(m_pos.size(), Vec2{});
    m_rad = m_nominal;
  }

  /// Body force of magnitude g (unit: m per unit time^2) away from the
  /// nearest boundary (the direction at the disc's present position) on every
  /// disc within `band` (unit: m) of the boundary, or on all when band = 0;
  /// g = 0 for none.
  void setLoad(Real g, Real band) {
    m_load = g;
    m_band = band;
    m_body.assign(g > 0 ? m_pos.size() : 0, Vec2{});
    const Real h = 1e-4 * m_rMin;
    for (std::size_t p = 0; p < m_body.size(); ++p) {
      const Vec2 x = m_pos[p];
      if (band > 0 && distance(x, band) < -band) continue;
      const Real lim = band > 0 ? 2 * band : Region::kNoLimit;
      const Vec2 grad{distance(x + Vec2{h, 0}, lim) - distance(x - Vec2{h, 0}, lim),
                      distance(x + Vec2{0, h}, lim) - distance(x - Vec2{0, h}, lim)};
      const Real len = length(grad);
      m_body[p] = len > 0 ? (-g / len) * grad : Vec2{};
    }
  }

  /// Minimise the energy with radii s rho_i by FIRE until the largest
  /// relative overlap is below `tol`; false if the packing jams first (the
  /// energy stalls above it) or after maxIterations. `exact` evaluates the
  /// boundary exactly at every step instead of linearising it.
  bool relax(Real s, Real tol, std::size_t maxIterations, bool exact) {
    setScale(s);
    m_exact = exact;
    Real checkEnergy = -1;
    return minimise(maxIterations, [&](std::size_t it, Real energy) {
      if (m_maxRelative < tol) return 1;
      if (it % kStallWindow == 0) {
        if (checkEnergy >= 0 && energy > kStallRatio * checkEnergy) return -1;
        checkEnergy = energy;
      }
      return 0;
    });
  }

  /// Minimise at scale s under the load until every disc is balanced to
  /// kBalance of the body force, or maxIterations; true if balanced.
  bool balance(Real s, std::size_t maxIterations) {
    setScale(s);
    m_exact = false;
    const Real limit = kBalance * kBalance * m_load * m_load;
    return minimise(maxIterations, [&](std::size_t, Real) {
      Real worst = 0;
      for (const Vec2& f : m_force) worst = std::max(worst, lengthSq(f));
      return worst < limit ? 1 : 0;
    });
  }

  /// Thermal agitation: `steps` steps of undamped dynamics (step kDtShake)
  /// from velocities of magnitude `speed` (unit: m per unit time) in random
  /// directions.
  void shake(Rng& rng, Real speed, std::size_t steps) {
    const std::size_t n = m_pos.size();
    for (std::size_t p = 0; p < n; ++p) {
      const Real a = 2 * kPi * rng.uniform();
      m_vel[p] = speed * Vec2{std::cos(a), std::sin(a)};
    }
    m_exact = false;
    // Agitation needs no precise boundary: coarser models, renewed afterwards.
    m_modelError = 1e-4;
    for (WallModel& w : m_model) w.valid = -1;
    for (std::size_t it = 0; it < steps; ++it) {
      ensureNeighbours();
      forces();
      ++iterations;
      Real moved = 0;
      for (std::size_t p = 0; p < n; ++p) {
        m_vel[p] += kDtShake * m_force[p];
        m_pos[p] += kDtShake * m_vel[p];
        moved = std::max(moved, lengthSq(m_pos[p] - m_builtPos[p]));
      }
      m_moved = std::sqrt(moved);
    }
    m_modelError = 1e-6;
    for (WallModel& w : m_model) w.valid = -1;
  }

  /// One sweep of radius swaps at the current scale: for every pair of
  /// nearby discs, in order, exchange their radii where that lowers the
  /// overlap energy (the pair's own overlap is unchanged by the exchange, and
  /// the multiset of radii, hence the size distribution, is kept exactly).
  /// Returns the number of swaps made.
  std::size_t swapSweep() {
    const std::size_t n = m_pos.size();
    const Real spread = m_scale * (m_rMax - m_rMin);
    const std::vector<ContactPair> near = findContacts(m_pos, m_rad, 2 * spread + m_skin);
    std::vector<std::uint32_t> start(n + 1, 0);
    for (const ContactPair& c : near) ++start[c.i + 1], ++start[c.j + 1];
    for (std::size_t p = 0; p < n; ++p) start[p + 1] += start[p];
    std::vector<std::uint32_t> adj(start.back());
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (const ContactPair& c : near) adj[fill[c.i]++] = c.j, adj[fill[c.j]++] = c.i;
    }
    std::vector<std::uint8_t> atWall(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
      const Real reach = m_scale * m_rMax + m_skin;
      atWall[p] = distance(m_pos[p], reach) > -reach;
    }
    // Energy of disc p's overlaps, except with q, at radius a.
    auto local = [&](std::uint32_t p, std::uint32_t q, Real a) {
      Real e = 0;
      for (std::uint32_t k = start[p]; k < start[p + 1]; ++k) {
        const std::uint32_t o = adj[k];
        if (o == q) continue;
        const Real reach = a + m_scale * m_nominal[o];
        const Real d2 = lengthSq(m_pos[o] - m_pos[p]);
        if (d2 >= reach * reach) continue;
        const Real overlap = reach - std::sqrt(d2);
        e += 0.5 * overlap * overlap;
      }
      if (atWall[p]) {
        const Real c = distance(m_pos[p], 2 * a) + a;
        if (c > 0) e += 0.5 * c * c;
      }
      return e;
    };
    std::size_t swaps = 0;
    for (const ContactPair& c : near) {
      const Real ri = m_scale * m_nominal[c.i];
      const Real rj = m_scale * m_nominal[c.j];
      if (ri == rj) continue;
      const Real before = local(c.i, c.j, ri) + local(c.j, c.i, rj);
      if (before == 0) continue;
      const Real after = local(c.i, c.j, rj) + local(c.j, c.i, ri);
      if (after < before * (1 - 1e-9)) {
        std::swap(m_nominal[c.i], m_nominal[c.j]);
        ++swaps;
      }
    }
    setScale(m_scale);
    m_built = false;
    return swaps;
  }

  /// Per disc, the sum of its overlaps and boundary crossing (unit: m) at
  /// the present positions: where the packing is jammed.
  std::vector<Real> pressures() {
    std::vector<Real> out(m_pos.size(), 0);
    ensureNeighbours();
    for (const Pair& c : m_pairs) {
      const Real overlap = m_rad[c.i] + m_rad[c.j] - length(m_pos[c.j] - m_pos[c.i]);
      if (overlap <= 0) continue;
      out[c.i] += overlap;
      out[c.j] += overlap;
    }
    for (const std::uint32_t p : m_wall) {
      out[p] += std::max<Real>(distance(m_pos[p], 2 * m_rad[p]) + m_rad[p], 0);
    }
    return out;
  }

  /// The largest overlap / (r_i + r_j), or crossing / r_i, with the boundary
  /// evaluated exactly.
  Real exactMaxRelative() {
    m_exact = true;
    ensureNeighbours();
    forces();
    m_exact = false;
    return m_maxRelative;
  }

  /// Move every disc and the boundary towards `centre` by `factor`:
  /// x -> centre + factor (x - centre), the region likewise (cumulative; the
  /// discs keep their radii).
  void contract(Vec2 centre, Real factor) {
    for (Vec2& x : m_pos) x = centre + factor * (x - centre);
    m_centre = centre;
    m_shrink *= factor;
    m_built = false;
    for (WallModel& w : m_model) w.valid = -1;
  }
  /// The region contracted by `shrink` about the last centre (1: itself);
  /// the discs stay where they are.
  void setShrink(Real shrink) {
    m_shrink = shrink;
    m_built = false;
    for (WallModel& w : m_model) w.valid = -1;
  }
  Real shrink() const { return m_shrink; }

  /// The largest overlap / (r_i + r_j), or crossing / r_i, at the last evaluation.
  Real maxRelative() const { return m_maxRelative; }
  const std::vector<Vec2>& positions() const { return m_pos; }
  const std::vector<Real>& nominal() const { return m_nominal; }
  /// Replace the discs (after a restore or a removal); velocities are reset
  /// and the load directions taken afresh.
  void reset(std::vector<Vec2> pos, std::vector<Real> nominal) {
    m_pos = std::move(pos);
    m_nominal = std::move(nominal);
    m_vel.assign(m_pos.size(), Vec2{});
    m_force.assign(m_pos.size(), Vec2{});
    m_rad.assign(m_pos.size(), 0);
    m_model.clear();
    m_built = false;
    setScale(m_scale);
    setLoad(m_load, m_band);
  }
  std::size_t iterations = 0;  ///< force evaluations, all calls

 private:
  // FIRE (Bitzek et al. 2006) from rest: done(iteration, energy) returns 1
  // when converged, -1 when stuck, 0 to go on.
  template <class Done>
  bool minimise(std::size_t maxIterations, Done&& done) {
    const std::size_t n = m_pos.size();
    std::fill(m_vel.begin(), m_vel.end(), Vec2{});
    Real dt = kDtStart;
    Real alpha = kAlphaStart;
    int positive = 0;
    for (std::size_t it = 0; it < maxIterations; ++it) {
      ensureNeighbours();
      const Real energy = forces();
      ++iterations;
      const int state = done(it, energy);
      if (state != 0) return state > 0;
      // Mix the velocity towards the force while the power is positive;
      // stop and shorten the step when it turns negative.
      Real power = 0, vv = 0, ff = 0;
      for (std::size_t p = 0; p < n; ++p) {
        power += dot(m_force[p], m_vel[p]);
        vv += lengthSq(m_vel[p]);
        ff += lengthSq(m_force[p]);
      }
      Real keep = 1;
      Real mix = 0;
      if (power > 0) {
        keep = 1 - alpha;
        mix = ff > 0 ? alpha * std::sqrt(vv / ff) : 0;
        if (++positive > kFireMinSteps) {
          dt = std::min(dt * kFireGrow, kDtMax);
          alpha *= kAlphaShrink;
        }
      } else {
        keep = 0;
        dt *= kFireShrink;
        alpha = kAlphaStart;
        positive = 0;
      }
      Real moved = 0;
      for (std::size_t p = 0; p < n; ++p) {
        m_vel[p] = keep * m_vel[p] + (mix + dt) * m_force[p];
        m_pos[p] += dt * m_vel[p];
        moved = std::max(moved, lengthSq(m_pos[p] - m_builtPos[p]));
      }
      m_moved = std::sqrt(moved);
    }
    return false;
  }

  void setScale(Real s) {
    m_scale = s;
    for (std::size_t p = 0; p < m_pos.size(); ++p) m_rad[p] = s * m_nominal[p];
  }

  // Rebuild the pair and boundary lists when a disc may have closed half the
  // skin since the last build, by moving or by growing.
  void ensureNeighbours() {
    const std::size_t n = m_pos.size();
    // Radii change only with the scale (or all at once, which unbuilds).
    if (m_built && 2 * m_moved + 2 * (m_scale - m_builtScale) * m_rMax < m_skin) return;
    m_built = true;
    m_builtPos = m_pos;
    m_builtScale = m_scale;
    m_moved = 0;
    m_pairs.clear();
    for (const ContactPair& c : findContacts(m_pos, m_rad, m_skin)) m_pairs.push_back({c.i, c.j});
    m_wall.clear();
    if (m_model.size() != n) m_model.assign(n, WallModel{});
    for (std::size_t p = 0; p < n; ++p) {
      const Real reach = m_rad[p] + m_skin;
      const WallModel& w = m_model[p];
      // The signed distance is 1-Lipschitz: a model, even a stale one, bounds it.
      const Real bound =
          w.valid >= 0 ? w.distance + length(m_pos[p] - w.at) : distance(m_pos[p], reach);
      if (bound > -reach) m_wall.push_back(static_cast<std::uint32_t>(p));
    }
  }

  // Boundary model of a disc near the boundary: the signed distance
  // linearised about the point `at` of its last exact evaluation, trusted
  // within `valid` of it. `valid` follows from the second differences of
  // four probes 1.5 kMaxValid r_min away, so that the linearisation errs by
  // less than m_modelError r_min (1e-6; 1e-4 while agitated); it is at most
  // kMaxValid r_min, and at a corner or a seam, where the probes see a kink,
  // it falls so low that the distance is in effect evaluated at every step.
  struct WallModel {
    Vec2 at;
    Real distance = 0;  // signed distance at `at`
    Vec2 normal;        // its unit gradient
    Real valid = -1;    // < 0: no model yet
  };
  static constexpr Real kMaxValid = 0.05;
  void refreshModel(std::uint32_t p) {
    WallModel& w = m_model[p];
    const Vec2 x = m_pos[p];
    const Real limit = 2 * m_rad[p] + m_skin;
    auto sd = [&](Vec2 q) { return distance(q, limit); };
    w.at = x;
    w.distance = sd(x);
    const Real h = 1e-4 * m_rMin;
    const Vec2 g{sd(x + Vec2{h, 0}) - sd(x - Vec2{h, 0}), sd(x + Vec2{0, h}) - sd(x - Vec2{0, h})};
    const Real len = length(g);
    w.normal = len > 0 ? (1 / len) * g : Vec2{};
    const Real probe = 1.5 * kMaxValid * m_rMin;
    Real bend = 0;  // largest second difference, about curvature * probe^2
    for (Vec2 e : {w.normal, perp(w.normal)}) {
      bend = std::max(bend, std::abs(sd(x + probe * e) + sd(x - probe * e) - 2 * w.distance));
    }
    const Real error = m_modelError * m_rMin;
    w.valid = bend > 0 ? std::min(kMaxValid * m_rMin, probe * std::sqrt(2 * error / bend))
                       : kMaxValid * m_rMin;
  }

  // Forces -grad E of E = sum 1/2 overlap^2 + sum 1/2 crossing^2, plus the
  // body forces; returns E and sets the largest overlap / (r_i + r_j) or
  // crossing / r_i.
  Real forces() {
    if (m_body.empty()) {
      std::fill(m_force.begin(), m_force.end(), Vec2{});
    } else {
      std::copy(m_body.begin(), m_body.end(), m_force.begin());
    }
    Real energy = 0;
    Real worst = 0;
    for (const Pair& c : m_pairs) {
      const Vec2 d = m_pos[c.j] - m_pos[c.i];
      const Real reach = m_rad[c.i] + m_rad[c.j];
      const Real d2 = lengthSq(d);
      if (d2 >= reach * reach) continue;
      const Real dist = std::sqrt(d2);
      const Real overlap = reach - dist;
      energy += 0.5 * overlap * overlap;
      if (overlap > worst * reach) worst = overlap / reach;
      if (!(dist > 0)) continue;
      const Vec2 f = (overlap / dist) * d;
      m_force[c.i] -= f;
      m_force[c.j] += f;
    }
    for (const std::uint32_t p : m_wall) {
      const Real r = m_rad[p];
      WallModel& w = m_model[p];
      Real moved = w.valid >= 0 ? length(m_pos[p] - w.at) : 0;
      if (w.valid < 0 || (moved > w.valid && w.distance + moved + r > 0)) {
        refreshModel(p);
        moved = 0;
      }
      if (w.distance + moved + r <= 0) continue;  // cannot reach the boundary yet
      const Real d = m_exact ? distance(m_pos[p], 2 * r + m_skin)
                             : w.distance + dot(w.normal, m_pos[p] - w.at);
      const Real crossing = d + r;
      if (crossing <= 0) continue;
      energy += 0.5 * crossing * crossing;
      worst = std::max(worst, crossing / r);
      m_force[p] -= crossing * w.normal;
    }
    m_maxRelative = worst;
    return energy;
  }

  // Signed distance to the boundary of the region contracted about
  // m_centre by m_shrink (the region itself when m_shrink = 1).
  Real distance(Vec2 x, Real limit = Region::kNoLimit) const {
    if (m_shrink == 1) return m_region.signedDistance(x, limit);
    return m_shrink *
           m_region.signedDistance(m_centre + (1 / m_shrink) * (x - m_centre), limit / m_shrink);
  }

  const Region& m_region;
  Vec2 m_centre;
  Real m_shrink = 1;
  Real m_rMin;
  Real m_rMax;
  Real m_skin;
  std::vector<Vec2> m_pos;
  std::vector<Real> m_nominal;
  std::vector<Vec2> m_vel;
  std::vector<Vec2> m_force;
  std::vector<Real> m_rad;   // current radii s rho_i (unit: m)
  std::vector<Vec2> m_body;  // body forces, empty without load
  Real m_load = 0;           // body force magnitude and band of setLoad
  Real m_band = 0;
  Real m_scale = 1;
  bool m_exact = false;
  Real m_maxRelative = 0;
  bool m_built = false;
  std::vector<Vec2> m_builtPos;
  Real m_builtScale = 0;
  Real m_modelError = 1e-6;  // error allowed to a boundary model (unit: r_min)
  Real m_moved = 0;          // largest displacement since the build (unit: m)
  struct Pair {
    std::uint32_t i;
    std::uint32_t j;
  };
  std::vector<Pair> m_pairs;
  std::vector<WallModel> m_model;     // per disc
  std::vector<std::uint32_t> m_wall;  // discs that may reach the boundary before the next build
};

// Clearance of the point p: the radius of the largest disc about p that
// overlaps no disc of the grid (at scale s) and stays inside; capped.
Real clearance(const Region& region, const DiscGrid& grid, const std::vector<Vec2>& pos,
               const std::vector<Real>& radius, Real s, Vec2 p, Real cap) {
  Real c = std::min(-region.signedDistance(p, cap), cap);
  grid.forEachNear(p, c + s * cap, [&](std::int32_t k) {
    c = std::min(c, length(pos[k] - p) - s * radius[k]);
    return true;
  });
  return c;
}

// Order the discs by rows of cells of size `cell` (unit: m), so that
// neighbours lie close in memory.
void sortByCells(const Box& box, Real cell, std::vector<Vec2>& pos, std::vector<Real>& radius) {
  const auto nx = static_cast<std::int64_t>(box.width() / cell) + 1;
  auto key = [&](Vec2 x) {
    const auto cx =
        std::clamp<std::int64_t>(static_cast<std::int64_t>((x.x - box.lo.x) / cell), 0, nx - 1);
    const auto cy = std::max<std::int64_t>(static_cast<std::int64_t>((x.y - box.lo.y) / cell), 0);
    return cy * nx + cx;
  };
  std::vector<std::uint32_t> order(pos.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return key(pos[a]) < key(pos[b]); });
  std::vector<Vec2> sortedPos(pos.size());
  std::vector<Real> sortedRadius(pos.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sortedPos[k] = pos[order[k]];
    sortedRadius[k] = radius[order[k]];
  }
  pos = std::move(sortedPos);
  radius = std::move(sortedRadius);
}

// After a jam at the step above scale s: remove discs from the unjammed
// packing `pos`, `nominal` (same indices as `pressure`, the jammed one's
// loads) where it jammed, the whole packing when the bulk jams, a narrow part
// or a crowded corner when that jams alone: the discs loaded above a tenth of
// the 98th-percentile load. They lose as much solid as growing them from s to
// 1 would add, plus `margin`, each the one of four random candidates
// whose radius is nearest to a radius drawn from `sizes`, so that the size
// distribution is kept. Returns the number removed.
std::size_t removeWhereJammed(const std::vector<Real>& pressure, Real s, Real margin,
                              const SizeDistribution& sizes, Rng& rng, std::vector<Vec2>& pos,
                              std::vector<Real>& nominal) {
  std::vector<Real> sorted = pressure;
  const std::size_t rank = sorted.size() * 98 / 100;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank),
                   sorted.end());
  const Real threshold = 0.1 * sorted[rank];
  std::vector<std::uint32_t> jammed;
  Real jammedSolid = 0;
  for (std::size_t k = 0; k < pressure.size(); ++k) {
    if (pressure[k] > threshold) {
      jammed.push_back(static_cast<std::uint32_t>(k));
      jammedSolid += kPi * nominal[k] * nominal[k];
    }
  }
  std::vector<std::uint8_t> removed(nominal.size(), 0);
  std::size_t count = 0;
  Real deficit = (1 - s * s * (1 - margin)) * jammedSolid;
  while (deficit > 0 && !jammed.empty()) {
    const Real want = sizes.sample(rng.uniform());
    std::size_t pick = 0;
    for (int t = 0; t < 4; ++t) {
      const auto k = static_cast<std::size_t>(rng.uniform() * static_cast<Real>(jammed.size()));
      if (t == 0 || std::abs(nominal[jammed[k]] - want) < std::abs(nominal[jammed[pick]] - want)) {
        pick = k;
      }
    }
    const std::uint32_t k = jammed[pick];
    removed[k] = 1;
    deficit -= kPi * nominal[k] * nominal[k];
    ++count;
    jammed[pick] = jammed.back();
    jammed.pop_back();
  }
  std::size_t m = 0;
  for (std::size_t k = 0; k < removed.size(); ++k) {
    if (removed[k]) continue;
    pos[m] = pos[k];
    nominal[m] = nominal[k];
    ++m;
  }
  pos.resize(m);
  nominal.resize(m);
  return count;
}

}  // namespace

DensePacking densify(const Region& region, const PackingParams& params,
                     const std::vector<Vec2>& frontPos, const std::vector<Real>& frontRadius,
                     Real solidArea, Real removalMargin) {
  const Real rMin = params.sizes.minRadius();
  const Real rMax = params.sizes.maxRadius();
  const Real area = region.area();
  Rng rng(params.seed ^ 0x6a09e667f3bcc909ull);  // a stream of its own, apart from the front's
  std::vector<Vec2> pos = frontPos;
  std::vector<Real> radius = frontRadius;
  Real solid = 0;
  for (Real r : radius) solid += kPi * r * r;
  // Extra radii from the size distribution, up to the solid area asked for.
  std::vector<Real> extra;
  while (true) {
    const Real r = params.sizes.sample(rng.uniform());
    const Real a = kPi * r * r;
    if (solid + 0.5 * a > solidArea) break;
    extra.push_back(r);
    solid += a;
  }
  // Shrink to the starting packing fraction, then drop each extra disc at the
  // point of largest clearance among 64 random trials.
  const Real s0 = std::min<Real>(std::sqrt(kStartFraction / (solid / area)), 1);
  const Box box = region.bounds();
  DiscGrid grid({box.lo - Vec2{2 * rMax, 2 * rMax}, box.hi + Vec2{2 * rMax, 2 * rMax}}, 2 * rMax);
  for (std::size_t k = 0; k < pos.size(); ++k) grid.insert(static_cast<std::int32_t>(k), pos[k]);
  const Vec2 fallback = region.interiorPoint();
  for (Real r : extra) {
    Vec2 best = fallback;
    Real bestClearance = -kFar;
    for (int t = 0; t < 64; ++t) {
      const Vec2 p{box.lo.x + rng.uniform() * box.width(), box.lo.y + rng.uniform() * box.height()};
      if (!region.contains(p, s0 * r)) continue;
      const Real c = clearance(region, grid, pos, radius, s0, p, rMax);
      if (c > bestClearance) {
        bestClearance = c;
        best = p;
      }
    }
    grid.insert(static_cast<std::int32_t>(pos.size()), best);
    pos.push_back(best);
    radius.push_back(r);
  }
  Real depth = rMax;
  for (const Vec2& x : pos) depth = std::max(depth, -region.signedDistance(x));
  sortByCells(box, 2 * rMax, pos, radius);

  DensePacking out;
  out.added = extra.size();
  Densifier fire(region, params, std::move(pos), std::move(radius));
  fire.setLoad(kLoad * kMargin * rMin * rMin / depth, 0);
  const Real top = 1 + kMargin;
  Real s = s0;
  bool ok = fire.relax(s, kStageTolerance, kMaxRelax, false);
  std::vector<Vec2> savedPos = fire.positions();
  std::vector<Real> savedNominal = fire.nominal();
  int removals = 0;
  while (s < top) {
    const Real next = std::min(s + kStep, top);
    const std::size_t before = fire.iterations;
    ok = fire.relax(next, kStageTolerance, kMaxRelax, false);
    if (!ok || fire.iterations - before > kShakeAfter) {
      // Near jamming: agitate; while still jammed, exchange radii where that
      // relieves overlaps.
      fire.shake(rng, kShakeSpeed * rMin, kShakeSteps);
      ok = fire.relax(next, kStageTolerance, kMaxRelax, false);
      for (int round = 0; round < kSwapRounds && !ok; ++round) {
        if (fire.swapSweep() == 0) break;
        ok = fire.relax(next, kStageTolerance, kRetryRelax, false);
      }
    }
    if (ok) {
      s = next;
      savedPos = fire.positions();
      savedNominal = fire.nominal();
      continue;
    }
    // Jammed before the nominal radii: back to the last unjammed packing,
    // less some discs from where it jammed.
    if (removals == kMaxRemovals) break;
    ++removals;
    out.removed += removeWhereJammed(fire.pressures(), s, removalMargin, params.sizes, rng,
                                     savedPos, savedNominal);
    fire.reset(savedPos, savedNominal);
    ok = fire.relax(s, kStageTolerance, kMaxRelax, false);
  }
  out.reached = ok && s == top;
  if (out.reached) {
    // Press the discs together from the boundary (the pressure on the bulk
    // equals the deepest one of the growth load), then check the margin
    // against the exact boundary.
    fire.setLoad(kLoad * kMargin * rMin * rMin / (kBand * rMax), kBand * rMax);
    fire.balance(top, kMaxBalance);
    fire.setLoad(0, 0);
    if (fire.exactMaxRelative() >= 0.5 * kMargin) {
      out.reached = fire.relax(top, kStageTolerance, kMaxRelax, true);
    }
  }
  out.iterations = fire.iterations;
  out.pos = fire.positions();
  out.radius = fire.nominal();
  return out;
}

bool press(const Region& region, const PackingParams& params, std::vector<Vec2>& pos,
           std::vector<Real>& radius, std::size_t& iterations) {
  if (pos.empty()) return false;
  Vec2 centre{};
  for (const Vec2& x : pos) centre += x;
  centre = (1 / Real(pos.size())) * centre;
  Densifier fire(region, params, pos, radius);
  const Real top = 1 + kMargin;
  if (!fire.relax(top, kStageTolerance, kMaxRelax, false)) return false;
  std::vector<Vec2> saved = fire.positions();
  Real savedShrink = 1;
  Real strain = kPressStart;
  int accepted = 0;
  for (int round = 0; round < kPressRounds && strain >= kPressEnd; ++round) {
    fire.contract(centre, 1 - strain);
    const bool ok = fire.relax(top, kStageTolerance, kPressRelax, false);
    if (ok) {
      saved = fire.positions();
      savedShrink = fire.shrink();
      ++accepted;
      strain = std::min(kPressGrow * strain, kPressStart);
    } else {
      fire.reset(saved, fire.nominal());
      fire.setShrink(savedShrink);
      strain *= 0.5;
    }
  }
  // Back in the full region: the contracted one lies inside it wherever the
  // region is star-shaped about the centre; elsewhere the exact relaxation
  // brings the discs back in.
  fire.reset(saved, fire.nominal());
  fire.setShrink(1);
  const bool ok =
      fire.exactMaxRelative() < 0.5 * kMargin || fire.relax(top, kStageTolerance, kMaxRelax, true);
  iterations += fire.iterations;
  if (!ok || accepted == 0) return false;
  pos = fire.positions();
  radius = fire.nominal();
  return true;
}

std::size_t fillHoles(const Region& region, const PackingParams& params, std::vector<Vec2>& pos,
                      std::vector<Real>& radius) {
  const Real rMin = params.sizes.minRadius();
  const Real rMax = params.sizes.maxRadius();
  const Box box = region.bounds();
  DiscGrid grid({box.lo - Vec2{2 * rMax, 2 * rMax}, box.hi + Vec2{2 * rMax, 2 * rMax}}, 2 * rMax);
  for (std::size_t k = 0; k < pos.size(); ++k) grid.insert(static_cast<std::int32_t>(k), pos[k]);
  Rng rng(params.seed ^ 0xbb67ae8584caa73bull);
  auto clear = [&](Vec2 p) { return clearance(region, grid, pos, radius, 1, p, rMax); };
  std::size_t added = 0;
  const Real step = 0.2 * rMin;
  for (Real y = box.lo.y + 0.5 * step; y < box.hi.y; y += step) {
    for (Real x = box.lo.x + 0.5 * step; x < box.hi.x; x += step) {
      Vec2 p{x, y};
      Real c = clear(p);
      if (c < 0.85 * rMin) continue;
      // Climb to the centre of the hole.
      for (Real move = 0.05 * rMin; move > 1e-3 * rMin && c < rMin;) {
        bool better = false;
        for (int dir = 0; dir < 8; ++dir) {
          const Real a = dir * kPi / 4;
          const Vec2 q = p + move * Vec2{std::cos(a), std::sin(a)};
          const Real cq = clear(q);
          if (cq > c) {
            c = cq;
            p = q;
            better = true;
          }
        }
        if (!better) move *= 0.5;
      }
      if (c < rMin) continue;
      const Real r = std::min(params.sizes.sample(rng.uniform()), c);
      grid.insert(static_cast<std::int32_t>(pos.size()), p);
      pos.push_back(p);
      radius.push_back(r);
      ++added;
    }
  }
  return added;
}

std::size_t settleLooseDiscs(const Region& region, Real tolerance, Real interiorDepth, Real reach,
                             std::vector<Vec2>& pos, const std::vector<Real>& radius) {
  const std::size_t n = pos.size();
  std::vector<std::uint8_t> interior(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    interior[p] = region.signedDistance(pos[p], interiorDepth) < -interiorDepth;
  }
  std::size_t moved = 0;
  for (int pass = 0; pass < 4; ++pass) {
    // Neighbours that a disc moving by up to `reach` could touch, even after
    // they moved by as much in this pass.
    const std::vector<ContactPair> near = findContacts(pos, radius, 2 * reach + tolerance);
    std::vector<std::uint32_t> start(n + 1, 0);
    for (const ContactPair& c : near) ++start[c.i + 1], ++start[c.j + 1];
    for (std::size_t p = 0; p < n; ++p) start[p + 1] += start[p];
    std::vector<std::uint32_t> adj(start.back());
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (const ContactPair& c : near) adj[fill[c.i]++] = c.j, adj[fill[c.j]++] = c.i;
    }
    auto gap = [&](std::uint32_t p, std::uint32_t q, Vec2 at) {
      return length(pos[q] - at) - radius[p] - radius[q];
    };
    std::size_t movedThisPass = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t* nb = adj.data() + start[i];
      const std::uint32_t nbCount = start[i + 1] - start[i];
      std::uint32_t contacts = 0;
      for (std::uint32_t k = 0; k < nbCount; ++k) contacts += gap(i, nb[k], pos[i]) < tolerance;
      if (contacts >= (interior[i] ? 2u : 1u)) continue;
      const Real a = radius[i];
      const Vec2 x = pos[i];
      // Free: inside, and no overlap (beyond round-off) with any neighbour.
      auto isFree = [&](Vec2 c) {
        if (!region.contains(c, a)) return false;
        for (std::uint32_t k = 0; k < nbCount; ++k) {
          if (gap(i, nb[k], c) < -1e-12 * a) return false;
        }
        return true;
      };
      Vec2 best = x;
      Real bestDistance = reach;
      auto consider = [&](Vec2 c) {
        const Real d = length(c - x);
        if (d < bestDistance && isFree(c)) {
          bestDistance = d;
          best = c;
        }
      };
      for (std::uint32_t u = 0; u < nbCount; ++u) {
        const std::uint32_t j = nb[u];
        const Real dj = a + radius[j];
        if (length(pos[j] - x) > dj + reach) continue;
        // Tangent to j and to a second neighbour k.
        for (std::uint32_t v = u + 1; v < nbCount; ++v) {
          const std::uint32_t k = nb[v];
          const Real dk = a + radius[k];
          const Vec2 e = pos[k] - pos[j];
          const Real d2 = lengthSq(e);
          const Real d = std::sqrt(d2);
          if (!(d > 0) || d >= dj + dk || d <= std::abs(dj - dk)) continue;
          const Real along = (dj * dj - dk * dk + d2) / (2 * d);
          const Real h = std::sqrt(std::max<Real>(dj * dj - along * along, 0));
          const Vec2 unit = (1 / d) * e;
          const Vec2 mid = pos[j] + along * unit;
          consider(mid + h * perp(unit));
          consider(mid - h * perp(unit));
        }
        // Tangent to j and to the boundary (discs near it only): where the
        // circle of radius dj about j meets the signed distance -a, bracketed
        // on 64 samples and refined by bisection, kept inside.
        if (interior[i] || region.signedDistance(pos[j], dj + a) <= -(dj + a)) continue;
        auto g = [&](Real t) {
          return region.signedDistance(pos[j] + dj * Vec2{std::cos(t), std::sin(t)}, 2 * a) + a;
        };
        packing_detail::forEachSignChangeOnCircle(g, 64, 40, [&](Real theta) {
          consider(pos[j] + dj * Vec2{std::cos(theta), std::sin(theta)});
        });
      }
      if (best == x) continue;
      pos[i] = best;
      ++movedThisPass;
    }
    moved += movedThisPass;
    if (movedThisPass == 0) break;
  }
  return moved;
}

}  // namespace debond
