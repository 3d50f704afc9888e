// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense sphere packing by radius growth and FIRE relaxation (packing3.h).
#include "specimen/packing3.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>

namespace debond {

namespace {

// How far below the jammed solid fraction the packing is set when the
// growth jams.
constexpr Real kJamMargin = 0.005;

// Uniform in [0, 1) from the top 53 bits: the same on every platform, unlike
// std::uniform_real_distribution.
Real uniform01(std::mt19937_64& rng) { return static_cast<Real>(rng() >> 11) * 0x1.0p-53; }

Real meanCubeRadius(const SizeDistribution& sizes) {
  if (sizes.table.size() == 1) return std::pow(sizes.table.front().radius, 3);
  Real sum = 0;
  for (std::size_t k = 1; k < sizes.table.size(); ++k) {
    const Real a = sizes.table[k - 1].radius;
    const Real b = sizes.table[k].radius;
    const Real w = sizes.table[k].fraction - sizes.table[k - 1].fraction;
    // Mean of r^3 for r uniform in [a, b]: (a + b)(a^2 + b^2) / 4.
    sum += w * (a + b) * (a * a + b * b) / 4;
  }
  return sum;
}

// Uniform cell grid over a box: spheres sorted into cells (counting sort),
// neighbours found in the 27 cells around a sphere's cell.
class CellGrid {
 public:
  void build(const Box3& box, Real cell, const std::vector<Vec3>& x) {
    m_lo = box.lo;
    m_cell = cell;
    const Vec3 s = box.size();
    m_n[0] = std::max<std::int64_t>(1, static_cast<std::int64_t>(s.x / cell) + 1);
    m_n[1] = std::max<std::int64_t>(1, static_cast<std::int64_t>(s.y / cell) + 1);
    m_n[2] = std::max<std::int64_t>(1, static_cast<std::int64_t>(s.z / cell) + 1);
    const auto cells = static_cast<std::size_t>(m_n[0] * m_n[1] * m_n[2]);
    m_start.assign(cells + 1, 0);
    m_cellOf.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      m_cellOf[i] = cellIndex(x[i]);
      ++m_start[m_cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) m_start[c + 1] += m_start[c];
    m_items.resize(x.size());
    std::vector<std::size_t> fill(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      m_items[fill[m_cellOf[i]]++] = static_cast<std::int32_t>(i);
    }
  }
  /// Calls f(j) for every sphere in the 27 cells around p's cell.
  template <class F>
  void forEachNear(Vec3 p, F&& f) const {
    const std::int64_t cx = coord(p.x - m_lo.x, 0);
    const std::int64_t cy = coord(p.y - m_lo.y, 1);
    const std::int64_t cz = coord(p.z - m_lo.z, 2);
    for (std::int64_t z = std::max<std::int64_t>(cz - 1, 0);
         z <= std::min<std::int64_t>(cz + 1, m_n[2] - 1); ++z) {
      for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0);
           y <= std::min<std::int64_t>(cy + 1, m_n[1] - 1); ++y) {
        for (std::int64_t xx = std::max<std::int64_t>(cx - 1, 0);
             xx <= std::min<std::int64_t>(cx + 1, m_n[0] - 1); ++xx) {
          const auto c = static_cast<std::size_t>((z * m_n[1] + y) * m_n[0] + xx);
          for (std::size_t k = m_start[c]; k < m_start[c + 1]; ++k) f(m_items[k]);
        }
      }
    }
  }
  std::size_t cellIndex(Vec3 p) const {
    return static_cast<std::size_t>((coord(p.z - m_lo.z, 2) * m_n[1] + coord(p.y - m_lo.y, 1)) *
                                        m_n[0] +
                                    coord(p.x - m_lo.x, 0));
  }

 private:
  std::int64_t coord(Real v, int axis) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(v / m_cell)), 0,
                                    m_n[axis] - 1);
  }
  Vec3 m_lo;
  Real m_cell = 1;
  std::int64_t m_n[3] = {1, 1, 1};
  std::vector<std::size_t> m_start;
  std::vector<std::size_t> m_cellOf;
  std::vector<std::int32_t> m_items;
};

// The relaxation: positions, current radii, a Verlet pair list and the list
// of spheres near the boundary.
class Relaxer {
 public:
  Relaxer(const Region3& region, std::vector<Vec3>& x, const std::vector<Real>& nominal, Real rMin,
          Real rMax)
      : m_region(region),
        m_x(x),
        m_nominal(nominal),
        m_rMin(rMin),
        m_rMax(rMax),
        m_box(region.bounds()),
        m_skin(0.4 * rMin) {
    const std::size_t n = x.size();
    m_r.resize(n);
    m_v.assign(n, Vec3{});
    m_f.assign(n, Vec3{});
  }

  void setWallMargin(Real margin) { m_wallMargin = margin; }

  void setScale(Real s) {
    m_scale = s;
    for (std::size_t i = 0; i < m_r.size(); ++i) m_r[i] = s * m_nominal[i];
  }

  struct Result {
    std::size_t iterations = 0;
    bool converged = false;
  };

  /// FIRE until the largest overlap and crossing are below tol, or maxIter.
  Result relax(Real tol, std::size_t maxIter) {
    Result res;
    constexpr Real kDt0 = 0.1;
    constexpr Real kDtMax = 0.2;
    constexpr Real kAlpha0 = 0.1;
    Real dt = kDt0;
    Real alpha = kAlpha0;
    int positive = 0;
    constexpr std::size_t kWindow = 200;
    constexpr Real kBig = 1e300;
    Real windowBest = kBig;
    Real previousBest = kBig;
    std::fill(m_v.begin(), m_v.end(), Vec3{});
    for (;;) {
      if (needsRebuild()) rebuild();
      const Real worst = forces();
      if (worst < tol) {
        res.converged = true;
        break;
      }
      if (res.iterations >= maxIter) break;
      // Jammed: over a window of iterations the largest overlap no longer
      // falls (FIRE has found a minimum of non-zero energy).
      windowBest = std::min(windowBest, worst);
      if (res.iterations > 0 && res.iterations % kWindow == 0) {
        if (windowBest > 0.8 * previousBest) break;
        previousBest = windowBest;
        windowBest = kBig;
      }
      ++res.iterations;
      // Semi-implicit Euler step (unit mass, unit stiffness), then FIRE mixing.
      Real power = 0;
      Real vv = 0;
      Real ff = 0;
      for (std::size_t i = 0; i < m_x.size(); ++i) {
        m_v[i] += dt * m_f[i];
        power += dot(m_f[i], m_v[i]);
        vv += lengthSq(m_v[i]);
        ff += lengthSq(m_f[i]);
      }
      if (power > 0) {
        const Real mix = ff > 0 ? alpha * std::sqrt(vv / ff) : 0;
        for (std::size_t i = 0; i < m_x.size(); ++i) {
          m_v[i] = (1 - alpha) * m_v[i] + mix * m_f[i];
        }
        if (++positive > 5) {
          dt = std::min(dt * 1.1, kDtMax);
          alpha *= 0.99;
        }
      } else {
        std::fill(m_v.begin(), m_v.end(), Vec3{});
        dt *= 0.5;
        alpha = kAlpha0;
        positive = 0;
      }
      Real maxStep = 0;
      for (std::size_t i = 0; i < m_x.size(); ++i) {
        const Vec3 step = dt * m_v[i];
        m_x[i] += step;
        maxStep = std::max(maxStep, lengthSq(step));
      }
      m_moved += std::sqrt(maxStep);
    }
    return res;
  }

  const std::vector<Real>& radii() const { return m_r; }

 private:
  bool needsRebuild() const {
    if (!m_built) return true;
    return 2 * m_moved + 2 * (m_scale - m_builtScale) * m_rMax > m_skin;
  }

  void rebuild() {
    const std::size_t n = m_x.size();
    m_grid.build(m_box, 2 * m_scale * m_rMax + m_skin, m_x);
    m_pairStart.assign(n + 1, 0);
    m_pairs.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = m_x[i];
      const Real ri = m_r[i];
      m_grid.forEachNear(xi, [&](std::int32_t j) {
        if (static_cast<std::size_t>(j) <= i) return;
        const Real reach = ri + m_r[static_cast<std::size_t>(j)] + m_skin;
        if (lengthSq(m_x[static_cast<std::size_t>(j)] - xi) < reach * reach) m_pairs.push_back(j);
      });
      m_pairStart[i + 1] = m_pairs.size();
    }
    m_nearBoundary.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Real reach = m_r[i] + m_skin;
      if (m_region.signedDistance(m_x[i], reach) > -reach - m_wallMargin) {
        m_nearBoundary.push_back(static_cast<std::int32_t>(i));
      }
    }
    m_moved = 0;
    m_builtScale = m_scale;
    m_built = true;
  }

  // Forces of the harmonic overlap energy; returns the largest overlap or
  // boundary crossing.
  Real forces() {
    const std::size_t n = m_x.size();
    std::fill(m_f.begin(), m_f.end(), Vec3{});
    Real worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 xi = m_x[i];
      const Real ri = m_r[i];
      Vec3 fi{};
      for (std::size_t k = m_pairStart[i]; k < m_pairStart[i + 1]; ++k) {
        const auto j = static_cast<std::size_t>(m_pairs[k]);
        const Vec3 d = m_x[j] - xi;
        const Real sum = ri + m_r[j];
        const Real d2 = lengthSq(d);
        if (d2 >= sum * sum) continue;
        const Real dist = std::sqrt(d2);
        const Real overlap = sum - dist;
        worst = std::max(worst, overlap);
        const Vec3 f = dist > 0 ? (overlap / dist) * d : Vec3{overlap, 0, 0};
        fi -= f;
        m_f[j] += f;
      }
      m_f[i] += fi;
    }
    for (const std::int32_t bi : m_nearBoundary) {
      const auto i = static_cast<std::size_t>(bi);
      // The wall stands m_wallMargin inside the boundary, so that a packing
      // converged to a tolerance of that size lies wholly inside.
      const Real crossing = m_region.signedDistance(m_x[i], m_r[i]) + m_r[i] + m_wallMargin;
      if (crossing <= 0) continue;
      worst = std::max(worst, crossing);
      m_f[i] -= crossing * m_region.gradient(m_x[i], 1e-4 * m_rMin);
    }
    return worst;
  }

  const Region3& m_region;
  std::vector<Vec3>& m_x;
  const std::vector<Real>& m_nominal;
  Real m_rMin;
  Real m_rMax;
  Box3 m_box;
  Real m_skin;
  Real m_scale = 1;
  Real m_wallMargin = 0;
  Real m_builtScale = 1;
  Real m_moved = 0;
  bool m_built = false;
  std::vector<Real> m_r;
  std::vector<Vec3> m_v;
  std::vector<Vec3> m_f;
  CellGrid m_grid;
  std::vector<std::size_t> m_pairStart;
  std::vector<std::int32_t> m_pairs;
  std::vector<std::int32_t> m_nearBoundary;
};

Real resolvedContactTolerance(const SpherePackParams& p) {
  return p.contactTolerance > 0 ? p.contactTolerance : 1e-3 * p.sizes.minRadius();
}

}  // namespace

std::vector<std::string> SpherePackParams::validate() const {
  std::vector<std::string> out = sizes.validate();
  if (!(porosity >= 0.35 && porosity <= 0.7)) {
    out.push_back("sphere packing: porosity must lie in [0.35, 0.7]");
  }
  if (!(contactTolerance >= 0)) out.push_back("sphere packing: contact tolerance must be >= 0");
  if (!(overlapTolerance >= 0)) out.push_back("sphere packing: overlap tolerance must be >= 0");
  if (!(initialScale > 0 && initialScale <= 1)) {
    out.push_back("sphere packing: initial scale must lie in (0, 1]");
  }
  if (!(growthFactor > 1 && growthFactor <= 2)) {
    out.push_back("sphere packing: growth factor must lie in (1, 2]");
  }
  if (maxIterations < 1) out.push_back("sphere packing: max iterations must be >= 1");
  return out;
}

std::array<Real, 3> symmetricEigenvalues(Real xx, Real yy, Real zz, Real xy, Real xz, Real yz) {
  const Real off = xy * xy + xz * xz + yz * yz;
  std::array<Real, 3> e{};
  if (off == 0) {
    e = {xx, yy, zz};
  } else {
    const Real q = (xx + yy + zz) / 3;
    const Real p2 = (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2 * off;
    const Real p = std::sqrt(p2 / 6);
    const Real bxx = (xx - q) / p;
    const Real byy = (yy - q) / p;
    const Real bzz = (zz - q) / p;
    const Real bxy = xy / p;
    const Real bxz = xz / p;
    const Real byz = yz / p;
    const Real det = bxx * (byy * bzz - byz * byz) - bxy * (bxy * bzz - byz * bxz) +
                     bxz * (bxy * byz - byy * bxz);
    const Real r = std::clamp<Real>(det / 2, -1, 1);
    const Real phi = std::acos(r) / 3;
    e[0] = q + 2 * p * std::cos(phi);
    e[2] = q + 2 * p * std::cos(phi + 2 * kPi / 3);
    e[1] = 3 * q - e[0] - e[2];
  }
  std::sort(e.begin(), e.end(), [](Real a, Real b) { return a > b; });
  return e;
}

SpherePackStats measureSpherePack(const Region3& region, const SpherePackParams& params,
                                  const std::vector<Vec3>& centre,
                                  const std::vector<Real>& radius) {
  SpherePackStats s;
  const std::size_t n = centre.size();
  s.count = n;
  s.targetPorosity = params.porosity;
  s.regionVolume = region.volume();
  for (const Real r : radius) s.solidVolume += 4.0 / 3.0 * kPi * r * r * r;
  s.porosity = s.regionVolume > 0 ? 1 - s.solidVolume / s.regionVolume : 0;
  s.contactTolerance = resolvedContactTolerance(params);
  if (n == 0) return s;
  const Real rMax = *std::max_element(radius.begin(), radius.end());

  std::vector<char> interior(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Real d = region.signedDistance(centre[i], 2 * rMax);
    interior[i] = d < -2 * rMax ? 1 : 0;
    s.maxCrossing = std::max<Real>(s.maxCrossing, region.signedDistance(centre[i]) + radius[i]);
    s.interiorCount += interior[i];
  }

  // The grid spans the centres (the region may be unbounded).
  Box3 span{centre.front(), centre.front()};
  for (const Vec3& c : centre) {
    span.lo = {std::min(span.lo.x, c.x), std::min(span.lo.y, c.y), std::min(span.lo.z, c.z)};
    span.hi = {std::max(span.hi.x, c.x), std::max(span.hi.y, c.y), std::max(span.hi.z, c.z)};
  }
  CellGrid grid;
  grid.build(span, 2 * rMax + s.contactTolerance, centre);
  std::vector<std::uint32_t> contacts(n, 0);
  Real fxx = 0, fyy = 0, fzz = 0, fxy = 0, fxz = 0, fyz = 0;
  std::size_t fabricCount = 0;
  for (std::size_t i = 0; i < n; ++i) {
    grid.forEachNear(centre[i], [&](std::int32_t jj) {
      const auto j = static_cast<std::size_t>(jj);
      if (j <= i) return;
      const Vec3 d = centre[j] - centre[i];
      const Real dist = length(d);
      const Real gap = dist - radius[i] - radius[j];
      if (gap >= s.contactTolerance) return;
      s.maxOverlapRatio = std::max(s.maxOverlapRatio, -gap / std::min(radius[i], radius[j]));
      ++s.contactCount;
      ++contacts[i];
      ++contacts[j];
      if ((interior[i] || interior[j]) && dist > 0) {
        const Vec3 u = (1 / dist) * d;
        fxx += u.x * u.x;
        fyy += u.y * u.y;
        fzz += u.z * u.z;
        fxy += u.x * u.y;
        fxz += u.x * u.z;
        fyz += u.y * u.z;
        ++fabricCount;
      }
    });
  }
  s.meanCoordination = 2.0 * static_cast<Real>(s.contactCount) / static_cast<Real>(n);
  std::size_t interiorContacts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!interior[i]) continue;
    interiorContacts += contacts[i];
    s.interiorRattlers += contacts[i] == 0 ? 1 : 0;
  }
  if (s.interiorCount > 0) {
    s.interiorCoordination =
        static_cast<Real>(interiorContacts) / static_cast<Real>(s.interiorCount);
  }
  if (fabricCount > 0) {
    const Real inv = 1 / static_cast<Real>(fabricCount);
    s.fabric =
        symmetricEigenvalues(fxx * inv, fyy * inv, fzz * inv, fxy * inv, fxz * inv, fyz * inv);
    s.anisotropy = s.fabric[0] - s.fabric[2];
  }

  std::vector<Real> sorted = radius;
  std::sort(sorted.begin(), sorted.end());
  const auto count = static_cast<Real>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Real f = params.sizes.cdf(sorted[k]);
    s.ksDistance = std::max({s.ksDistance, std::abs(f - static_cast<Real>(k) / count),
                             std::abs(f - static_cast<Real>(k + 1) / count)});
  }
  return s;
}

SpherePack packSpheres(const Region3& region, const SpherePackParams& params) {
  std::vector<std::string> problems = params.validate();
  const Box3 box = region.empty() ? Box3{} : region.bounds();
  if (region.empty() || !box.isFinite() || box.isEmpty()) {
    problems.push_back("sphere packing: the region must be non-empty and bounded");
  }
  if (!problems.empty()) {
    std::string all;
    for (const std::string& p : problems) all += (all.empty() ? "" : "; ") + p;
    throw std::invalid_argument(all);
  }
  const Real rMin = params.sizes.minRadius();
  const Real rMax = params.sizes.maxRadius();
  const Real volume = region.volume();
  const Real meanSphere = 4.0 / 3.0 * kPi * meanCubeRadius(params.sizes);
  const auto n0 =
      static_cast<std::size_t>(std::llround((1 - params.porosity) * volume / meanSphere));
  if (n0 == 0) throw std::invalid_argument("sphere packing: the region is too small for a sphere");

  std::mt19937_64 rng(params.seed);
  // Stratified radii, then a Fisher-Yates shuffle.
  std::vector<Real> nominal(n0);
  for (std::size_t k = 0; k < n0; ++k) {
    nominal[k] =
        params.sizes.sample((static_cast<Real>(k) + uniform01(rng)) / static_cast<Real>(n0));
  }
  for (std::size_t k = n0 - 1; k > 0; --k) {
    const auto j = std::min<std::size_t>(
        k, static_cast<std::size_t>(uniform01(rng) * static_cast<Real>(k + 1)));
    std::swap(nominal[k], nominal[j]);
  }
  // Centres uniform in the region, spheres at the initial scale inside.
  const Real s0 = params.initialScale;
  std::vector<Vec3> x(n0);
  const Vec3 size = box.size();
  for (std::size_t i = 0; i < n0; ++i) {
    const Real margin = s0 * nominal[i];
    for (std::size_t attempt = 0;; ++attempt) {
      if (attempt > 1000000) {
        throw std::invalid_argument("sphere packing: no room for a sphere in the region");
      }
      const Real ux = uniform01(rng);
      const Real uy = uniform01(rng);
      const Real uz = uniform01(rng);
      const Vec3 p{box.lo.x + ux * size.x, box.lo.y + uy * size.y, box.lo.z + uz * size.z};
      if (region.contains(p, margin)) {
        x[i] = p;
        break;
      }
    }
  }
  // Order the spheres by cell, for memory locality in the relaxation.
  {
    CellGrid grid;
    grid.build(box, 2 * rMax, x);
    std::vector<std::size_t> order(n0);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::vector<std::size_t> key(n0);
    for (std::size_t i = 0; i < n0; ++i) key[i] = grid.cellIndex(x[i]);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    std::vector<Vec3> xs(n0);
    std::vector<Real> rs(n0);
    for (std::size_t k = 0; k < n0; ++k) {
      xs[k] = x[order[k]];
      rs[k] = nominal[order[k]];
    }
    x.swap(xs);
    nominal.swap(rs);
  }

  const Real finalTol = params.overlapTolerance > 0 ? params.overlapTolerance : 5e-4 * rMin;
  const Real stageTol = std::max(finalTol, 2e-2 * rMin);
  std::size_t iterations = 0;
  std::size_t stages = 0;
  std::size_t removed = 0;
  Real s = s0;
  Real sPrev = s0;
  Real growth = params.growthFactor;
  bool converged = false;
  std::optional<Relaxer> relaxer;
  relaxer.emplace(region, x, nominal, rMin, rMax);
  relaxer->setWallMargin(finalTol);
  relaxer->setScale(s);
  for (;;) {
    const bool last = s >= 1;
    const std::size_t budget =
        params.maxIterations > iterations ? params.maxIterations - iterations : 0;
    if (budget == 0) break;
    const auto r = relaxer->relax(last ? finalTol : stageTol,
                                  std::min<std::size_t>(budget, last ? 20000 : 1500));
    iterations += r.iterations;
    ++stages;
    if (r.converged) {
      if (last) {
        converged = true;
        break;
      }
      // Larger steps while the relaxation is quick, smaller near jamming.
      if (r.iterations < 30) {
        growth = 1 + std::min(2 * (growth - 1), params.growthFactor - 1);
      } else if (r.iterations > 150) {
        growth = 1 + 0.5 * (growth - 1);
      }
      sPrev = s;
      s = std::min<Real>(1, s * std::max<Real>(growth, 1.001));
      relaxer->setScale(s);
      continue;
    }
    // Jammed at scale s: remove random spheres down to 2 % below the jammed
    // solid fraction and grow on from the last relaxed scale.
    const Real keep = s * s * s * (1 - kJamMargin);
    const std::size_t drop = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil((1 - keep) * static_cast<Real>(x.size()))));
    if (drop >= x.size()) break;
    std::vector<char> gone(x.size(), 0);
    for (std::size_t k = 0; k < drop;) {
      const auto j = std::min<std::size_t>(
          x.size() - 1, static_cast<std::size_t>(uniform01(rng) * static_cast<Real>(x.size())));
      if (!gone[j]) {
        gone[j] = 1;
        ++k;
      }
    }
    std::size_t w = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (gone[i]) continue;
      x[w] = x[i];
      nominal[w] = nominal[i];
      ++w;
    }
    x.resize(w);
    nominal.resize(w);
    removed += drop;
    s = sPrev;
    growth = 1 + 0.5 * (growth - 1);
    relaxer.emplace(region, x, nominal, rMin, rMax);
    relaxer->setWallMargin(finalTol);
    relaxer->setScale(s);
  }
  const std::size_t n = x.size();
  // Spheres still crossing the boundary move inside along the gradient.
  for (std::size_t i = 0; i < n; ++i) {
    for (int pass = 0; pass < 8; ++pass) {
      const Real crossing = region.signedDistance(x[i], nominal[i]) + nominal[i];
      if (crossing <= 0) break;
      x[i] -= (crossing + 1e-9 * nominal[i]) * region.gradient(x[i], 1e-4 * rMin);
    }
  }

  SpherePack pack;
  pack.centre = std::move(x);
  pack.radius = std::move(nominal);
  pack.stats = measureSpherePack(region, params, pack.centre, pack.radius);
  pack.stats.iterations = iterations;
  pack.stats.stages = stages;
  pack.stats.converged = converged;
  pack.stats.removed = removed;
  return pack;
}

}  // namespace debond
