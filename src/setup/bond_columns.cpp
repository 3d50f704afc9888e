// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Per-bond coefficient columns <-> each model's Coeffs (bond_columns.h).
// For the point bonds (contact and softening), whose parameters are already
// in force units, a column takes the place of the rule's parameter and the
// law's own derivation runs: an unset shear stiffness still follows kn by the
// rule's stiffness ratio, an Up_max from a fracture energy follows fn_c. The
// parallel bond's rule is per area, so its columns replace the derived
// coefficients; an unset ks and k_rot follow kn as the rule's would.
#include "setup/bond_columns.h"

#include <variant>

namespace debond {

namespace {

using C = BondColumn;

std::optional<Real> get(const CsvBond& row, C c) { return row.coeff[std::size_t(c)]; }
void put(CsvBond& row, C c, Real v) { row.coeff[std::size_t(c)] = v; }

ContactBond::Coeffs coeffsOf(const ContactBond::Params& rule, const CsvBond& row, Real ri, Real rj,
                             Real thickness) {
  ContactBond::Params p = rule;
  if (const auto kn = get(row, C::Kn)) {
    p.normalStiffness = *kn;
    p.modulus = 0;
  }
  if (const auto ks = get(row, C::Ks)) p.shearStiffness = *ks;
  if (const auto f = get(row, C::Fnc)) p.tensileStrength = *f;
  if (const auto f = get(row, C::Fsc)) p.shearStrength = *f;
  return ContactBond::derive(p, ri, rj, thickness);
}

SofteningBond::Coeffs coeffsOf(const SofteningBond::Params& rule, const CsvBond& row, Real ri,
                               Real rj, Real thickness) {
  SofteningBond::Params p = rule;
  if (const auto kn = get(row, C::Kn)) {
    p.normalStiffness = *kn;
    p.modulus = 0;
  }
  if (const auto ks = get(row, C::Ks)) p.shearStiffness = *ks;
  if (const auto f = get(row, C::Fnc)) {
    p.tensileStrength = *f;
    p.tensileStress = 0;
  }
  if (const auto f = get(row, C::Fsc)) {
    p.shearStrength = *f;
    p.shearStress = 0;
  }
  if (const auto up = get(row, C::UpMax)) {
    p.maxPlasticDisp = *up;
    p.fractureEnergy = 0;
  }
  return SofteningBond::derive(p, ri, rj, thickness);
}

ParallelBond::Coeffs coeffsOf(const ParallelBond::Params& rule, const CsvBond& row, Real ri,
                              Real rj, Real thickness) {
  ParallelBond::Coeffs c = ParallelBond::derive(rule, ri, rj, thickness);
  if (const auto kn = get(row, C::Kn)) {
    // kn = kn_b A: the rule's ks_b (when it follows from the ratio) and
    // kn_b J follow the bond's kn_b = kn / A.
    const Real radius = rule.radiusMultiplier * std::min(ri, rj);
    const Real area = 2 * radius * thickness;
    const Real inertia = (2.0 / 3.0) * radius * radius * radius * thickness;
    c.kn = *kn;
    if (rule.shearStiffness == 0) c.ks = *kn / rule.stiffnessRatio;
    c.kRot = *kn / area * inertia;
  }
  if (const auto v = get(row, C::Ks)) c.ks = *v;
  if (const auto v = get(row, C::KRot)) c.kRot = *v;
  if (const auto v = get(row, C::Fnc)) c.tensileForce = *v;
  if (const auto v = get(row, C::Fsc)) c.shearForce = *v;
  if (const auto v = get(row, C::MomentArm)) c.momentArm = *v;
  if (const auto v = get(row, C::TanPhi)) c.shearSlope = *v;
  return c;
}

/// Whether model M takes per-bond columns (has a coeffsOf above).
template <class M>
constexpr bool kHasColumns = requires(const typename M::Params& p, const CsvBond& row) {
  coeffsOf(p, row, 1.0, 1.0, 1.0);
};

}  // namespace

bool bondColumnApplies(std::string_view model, BondColumn column) {
  bool columns = false;
  visitBondModel(model, [&](auto tag) { columns = kHasColumns<typename decltype(tag)::Model>; });
  if (!columns) return false;  // a model without columns takes the rule's parameters only
  switch (column) {
    case C::Kn:
    case C::Ks:
    case C::Fnc:
    case C::Fsc:
      return true;
    case C::KRot:
    case C::MomentArm:
    case C::TanPhi:
      return model == ParallelBond::kName;
    case C::UpMax:
      return model == SofteningBond::kName;
  }
  return false;
}

void installBondWithColumns(World& w, std::uint32_t i, std::uint32_t j, const BondRule& rule,
                            const CsvBond& row) {
  installBond(w, i, j, rule);
  bool any = false;
  for (const auto& v : row.coeff) any |= v.has_value();
  if (!any) return;
  const ParticleStore& P = w.particles;
  std::visit(
      [&](const auto& params) {
        using Params = std::decay_t<decltype(params)>;
        forEachBondModel([&](auto tag) {
          using M = typename decltype(tag)::Model;
          if constexpr (std::is_same_v<typename M::Params, Params> && kHasColumns<M>)
            std::get<BondStore<M>>(w.bonds).coeffs.back() =
                coeffsOf(params, row, P.radius[i], P.radius[j], w.settings.thickness);
        });
      },
      rule.params);
}

void setBondColumns(const ContactBond::Coeffs& c, CsvBond& row) {
  put(row, C::Kn, c.kn);
  put(row, C::Ks, c.ks);
  put(row, C::Fnc, c.fnc);
  put(row, C::Fsc, c.fsc);
}

void setBondColumns(const ParallelBond::Coeffs& c, CsvBond& row) {
  put(row, C::Kn, c.kn);
  put(row, C::Ks, c.ks);
  put(row, C::KRot, c.kRot);
  put(row, C::Fnc, c.tensileForce);
  put(row, C::Fsc, c.shearForce);
  put(row, C::MomentArm, c.momentArm);
  put(row, C::TanPhi, c.shearSlope);
}

void setBondColumns(const SofteningBond::Coeffs& c, CsvBond& row) {
  put(row, C::Kn, c.kn);
  put(row, C::Ks, c.ks);
  put(row, C::Fnc, c.fnc);
  put(row, C::Fsc, c.fsc);
  put(row, C::UpMax, c.upMax);
}

}  // namespace debond
