// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// World -> particle and bond rows (specimen_export.h).
#include "setup/specimen_export.h"

#include <string>

#include "setup/bond_columns.h"

namespace debond {

SpecimenRows specimenRows(const World& w, Real densityScale) {
  SpecimenRows out;
  const ParticleStore& P = w.particles;
  out.particles.reserve(P.size());
  for (std::uint32_t t = 0; t < P.tagToIndex.size(); ++t) {
    const std::uint32_t p = P.indexOf(t);
    CsvParticle row;
    row.pos = P.pos[p];
    row.radius = P.radius[p];
    row.group = w.groupNames.at(std::size_t(P.group[p]));
    row.tag = t;
    row.vel = P.vel[p];
    row.spin = P.spin[p];
    // The disc's density from its mass: rho = m / (pi r^2 t), unscaled.
    row.density =
        P.mass[p] / (kPi * P.radius[p] * P.radius[p] * w.settings.thickness) / densityScale;
    out.particles.push_back(std::move(row));
  }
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
      out.bonds.push_back(std::move(row));
    }
  });
  return out;
}

}  // namespace debond
