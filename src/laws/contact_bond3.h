// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D contact bond (docs/models.md, "3D laws"): contact_bond.h with the
// vector shear force, the same Params (and scenario keys) and Coeffs:
//   Fn <- Fn + Kn dUn,  Fs <- carry(Fs) - Ks dUs
//   breaks when  tension = -Fn >= Fnc   or   |Fs| >= Fsc   (strengths in N)
// Kn from a modulus as the 3D linear contact: Ec pi min(Ri,Rj)^2 / (Ri + Rj).
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "laws/bond_common.h"
#include "laws/contact_bond.h"
#include "laws/linear_slip3.h"

namespace debond {

struct ContactBond3 {
  static constexpr std::string_view kName = ContactBond::kName;
  static constexpr bool kReplacesContact = ContactBond::kReplacesContact;
  using Params = ContactBond::Params;
  using Coeffs = ContactBond::Coeffs;

  static Coeffs derive(const Params& p, Real ri, Real rj) {
    Coeffs c;
    c.kn = contactNormalStiffness3(
        LinearContactParams{.normalStiffness = p.normalStiffness, .modulus = p.modulus}, ri, rj);
    c.ks = p.shearStiffness > 0 ? p.shearStiffness : c.kn / p.stiffnessRatio;
    c.fnc = p.tensileStrength;
    c.fsc = p.shearStrength;
    return c;
  }

  static Real strainEnergy(const Coeffs& c, const BondState3& s) {
    return 0.5 * s.normal * s.normal / c.kn + 0.5 * lengthSq(s.shear) / c.ks;
  }

  /// Strain energy at the start of the step plus the step's trapezoidal work
  /// with zero end force (as ContactBond::breakRelease).
  static Real breakRelease(const Coeffs& c, const BondState3& s, const ContactFrame3& f) {
    const Real work = 0.5 * (s.normal * f.dUn - dot(carry(f, s.shear), f.dUs));
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// The trial forces into `q`, true when below both strengths.
  static bool elasticStep(const Coeffs& c, const ContactFrame3& f, const BondState3& s,
                          BondTrial3& q) {
    q = trialForces3(c.kn, c.ks, f, s);
    const Real tension = -q.normal;
    return !((tension >= c.fnc) | (lengthSq(q.shear) >= c.fsc * c.fsc));
  }
  static void keepElastic(BondState3& s, const BondTrial3& q) { keepTrial(s, q); }

  static BondStepResult3 step(const Coeffs& c, const ContactFrame3& f, BondState3& s) {
    return brittleStep<ContactBond3>(c, f, s);
  }

  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  static Real rotStiffness(const Coeffs&) { return 0; }
};

}  // namespace debond
