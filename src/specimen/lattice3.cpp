// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regular sphere lattices (lattice3.h).
#include "specimen/lattice3.h"

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

namespace debond {

SphereLattice fillLattice3(const Region3& region, const Lattice3Params& params) {
  const Real r = params.radius;
  if (!(r > 0)) throw std::invalid_argument("lattice: the radius must be > 0");
  if (!(params.jitter >= 0)) throw std::invalid_argument("lattice: the jitter must be >= 0");
  if (region.empty() || !region.bounds().isFinite()) {
    throw std::invalid_argument("lattice: the region must be non-empty and bounded");
  }
  const Box3 box = region.bounds();
  const Vec3 origin = params.origin ? *params.origin : box.lo + Vec3{r, r, r};

  // Lattice vectors: a cell of size (ax, ay, az) holding the basis points.
  Vec3 cell;
  std::vector<Vec3> basis;
  switch (params.kind) {
    case Lattice3Kind::SimpleCubic:
      cell = {2 * r, 2 * r, 2 * r};
      basis = {{0, 0, 0}};
      break;
    case Lattice3Kind::Fcc: {
      const Real a = 2 * std::sqrt(2.0) * r;
      cell = {a, a, a};
      basis = {{0, 0, 0}, {a / 2, a / 2, 0}, {a / 2, 0, a / 2}, {0, a / 2, a / 2}};
      break;
    }
    case Lattice3Kind::Hcp: {
      const Real h = std::sqrt(3.0) * r;            // row spacing in a layer
      const Real c = 2 * std::sqrt(2.0 / 3.0) * r;  // layer spacing
      cell = {2 * r, 2 * h, 2 * c};
      // Layer A: rows at y = 0 and y = h (shifted by R); layer B shifted by
      // (R, h / 3).
      basis = {{0, 0, 0}, {r, h, 0}, {r, h / 3, c}, {0, h + h / 3, c}};
      break;
    }
  }
  auto range = [](Real lo, Real hi, Real o, Real step) {
    return std::array<long, 2>{static_cast<long>(std::floor((lo - o) / step)) - 1,
                               static_cast<long>(std::ceil((hi - o) / step)) + 1};
  };
  const auto ix = range(box.lo.x, box.hi.x, origin.x, cell.x);
  const auto iy = range(box.lo.y, box.hi.y, origin.y, cell.y);
  const auto iz = range(box.lo.z, box.hi.z, origin.z, cell.z);
  // Spheres touching the boundary from inside are kept despite rounding.
  const Real slack = 1e-9 * r;
  SphereLattice out;
  std::mt19937_64 rng(params.seed);
  auto jitter = [&]() {
    return params.jitter * r * (2 * (static_cast<Real>(rng() >> 11) * 0x1.0p-53) - 1);
  };
  for (long k = iz[0]; k <= iz[1]; ++k) {
    for (std::size_t bz = 0; bz < basis.size(); ++bz) {
      // Basis points sharing a height form one layer; visit layers in order.
      if (bz > 0 && basis[bz].z == basis[bz - 1].z) continue;
      for (long j = iy[0]; j <= iy[1]; ++j) {
        for (std::size_t b = bz; b < basis.size() && basis[b].z == basis[bz].z; ++b) {
          for (long i = ix[0]; i <= ix[1]; ++i) {
            const Vec3 p = origin +
                           Vec3{static_cast<Real>(i) * cell.x, static_cast<Real>(j) * cell.y,
                                static_cast<Real>(k) * cell.z} +
                           basis[b];
            if (region.signedDistance(p, r) > -r + slack) continue;
            Vec3 q = p;
            if (params.jitter > 0) {
              const Real dx = jitter();
              const Real dy = jitter();
              const Real dz = jitter();
              q += Vec3{dx, dy, dz};
            }
            out.centre.push_back(q);
            out.radius.push_back(r);
          }
        }
      }
    }
  }
  return out;
}

}  // namespace debond
