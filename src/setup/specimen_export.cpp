// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// World -> particle and bond rows (specimen_export.h).
#include "setup/specimen_export.h"

#include <string>

#include "setup/bond_columns.h"

namespace debond {

namespace {

/// Every bond of `w`: its particles' tags, kind label, model, state and (2D)
/// coefficients.
template <class W>
std::vector<CsvBond> bondRows(const W& w) {
  std::vector<CsvBond> out;
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    for (std::size_t b = 0; b < store.size(); ++b) {
      CsvBond row;
      row.tagI = store.tagI[b];
      row.tagJ = store.tagJ[b];
      row.kind = w.bondKindNames.at(store.kind[b]);
      row.model = std::string(M::kName);
      setBondColumns(store.coeffs[b], row);
      switch (store.state[b].status) {
        case BondStatus::Intact:
          row.state = "intact";
          break;
        case BondStatus::Yielded:
          row.state = "yielded";
          break;
        case BondStatus::Broken:
          row.state = "broken";
          break;
      }
      out.push_back(std::move(row));
    }
  });
  return out;
}

}  // namespace

namespace {

/// One row per particle in tag order: position, radius, group, tag,
/// velocity, spin, and the density `densityOf(p)`.
template <class Row, class W, class Density>
std::vector<Row> particleRows(const W& w, Density&& densityOf) {
  std::vector<Row> out;
  const auto& P = w.particles;
  out.reserve(P.size());
  for (std::uint32_t t = 0; t < P.tagToIndex.size(); ++t) {
    const std::uint32_t p = P.indexOf(t);
    Row row;
    row.pos = P.pos[p];
    row.radius = P.radius[p];
    row.group = w.groupNames.at(std::size_t(P.group[p]));
    row.tag = t;
    row.vel = P.vel[p];
    row.spin = P.spin[p];
    row.density = densityOf(p);
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

SpecimenRows specimenRows(const World& w, Real densityScale) {
  const ParticleStore& P = w.particles;
  // The disc's density from its mass: rho = m / (pi r^2 t), unscaled.
  return {particleRows<CsvParticle>(
              w,
              [&](std::uint32_t p) {
                return P.mass[p] / (kPi * P.radius[p] * P.radius[p] * w.settings.thickness) /
                       densityScale;
              }),
          bondRows(w)};
}

SpecimenRows3 specimenRows(const World3& w, Real densityScale) {
  const ParticleStore3& P = w.particles;
  // The sphere's density from its mass: rho = m / (4/3 pi r^3), unscaled.
  return {particleRows<CsvParticle3>(w,
                                     [&](std::uint32_t p) {
                                       const Real r = P.radius[p];
                                       return P.mass[p] / (4 * kPi / 3 * r * r * r) / densityScale;
                                     }),
          bondRows(w)};
}

}  // namespace debond
