// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D contact softening bond (docs/models.md, "3D laws"): the law of
// softening_bond.h on magnitudes (SofteningBond::soften: yield, softening,
// the implicit return, breaking and the dissipated work, on T = max(-Fn, 0)
// and |Fs|), with the vector shear force carried to each new plane. The
// plastic increment is parallel to the force in the (n, Fs) plane, so the
// return keeps the direction of the trial shear force and scales its
// magnitude. Same Params (and scenario keys) and Coeffs as 2D; from the radii:
//   Kn = Ec pi min(Ri,Rj)^2 / (Ri + Rj)   (the 3D linear contact's modulus form)
//   A = pi Rm^2, Rm = (Ri + Rj) / 2       (strengths as stresses, Up_max from G)
// so that one bond pulled apart in pure tension dissipates G A.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "laws/bond_common.h"
#include "laws/linear_slip3.h"
#include "laws/softening_bond.h"

namespace debond {

struct SofteningBond3 {
  static constexpr std::string_view kName = SofteningBond::kName;
  static constexpr bool kReplacesContact = SofteningBond::kReplacesContact;
  using Params = SofteningBond::Params;
  using Coeffs = SofteningBond::Coeffs;

  static Coeffs derive(const Params& p, Real ri, Real rj) {
    Coeffs c;
    c.kn = contactNormalStiffness3(
        LinearContactParams{.normalStiffness = p.normalStiffness, .modulus = p.modulus}, ri, rj);
    c.ks = p.shearStiffness > 0 ? p.shearStiffness : c.kn / p.stiffnessRatio;
    const Real rm = 0.5 * (ri + rj);
    c.area = kPi * rm * rm;
    SofteningBond::setStrengths(p, c);
    return c;
  }

  static Real strainEnergy(const Coeffs& c, const BondState3& s) {
    return 0.5 * s.normal * s.normal / c.kn + 0.5 * lengthSq(s.shear) / c.ks;
  }

  /// Strain energy at the start of the step plus the step's trapezoidal work
  /// with zero end force.
  static Real breakRelease(const Coeffs& c, const BondState3& s, const ContactFrame3& f) {
    const Real work = 0.5 * (s.normal * f.dUn - dot(carry(f, s.shear), f.dUs));
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// The cheap elastic test: the trial into `q`, true when its force stays
  /// below the weaker softened strength (elastic at any angle).
  static bool elasticStep(const Coeffs& c, const ContactFrame3& f, const BondState3& s,
                          BondTrial3& q) {
    q = trialForces3(c.kn, c.ks, f, s);
    const Real tension = std::max(-q.normal, Real(0));
    const Real softened = s.plasticDisp > 0 ? std::max(1 - s.plasticDisp / c.upMax, Real(0)) : 1;
    const Real weakest = std::min(c.fnc, c.fsc) * softened;
    return tension * tension + lengthSq(q.shear) <= weakest * weakest;
  }
  static void keepElastic(BondState3& s, const BondTrial3& q) { keepTrial(s, q); }

  static BondStepResult3 step(const Coeffs& c, const ContactFrame3& f, BondState3& s) {
    BondStepResult3 r;
    if (s.status == BondStatus::Broken) return r;
    BondTrial3 q;
    if (elasticStep(c, f, s, q)) {
      keepElastic(s, q);
      r.force = frameForce(q);
      return r;
    }
    const Real tension = std::max(-q.normal, Real(0));
    const Real shear = length(q.shear);
    const SofteningBond::Softening soft =
        SofteningBond::soften(c, tension, shear, tension * tension + shear * shear, s.plasticDisp);
    if (soft.outcome == SofteningBond::Outcome::Elastic) {
      keepElastic(s, q);
      r.force = frameForce(q);
      return r;
    }
    if (soft.outcome == SofteningBond::Outcome::Broken) {
      r.dissipated = breakRelease(c, s, f);
      r.broke = true;
      s.dissipated += r.dissipated;
      clearForces(s);
      s.status = BondStatus::Broken;
      return r;
    }
    const SofteningBond::ReturnPoint& p = soft.point;
    r.dissipated = soft.dissipated;
    s.plasticDisp += p.dUp;
    s.dissipated += r.dissipated;
    if (tension > 0) q.normal = -p.tension;  // compression stays elastic
    q.shear = shear > 0 ? (p.shear / shear) * q.shear : Vec3{};
    keepElastic(s, q);
    r.yielded = s.status == BondStatus::Intact;
    s.status = BondStatus::Yielded;
    r.force = frameForce(q);
    return r;
  }

  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  static Real rotStiffness(const Coeffs&) { return 0; }
};

}  // namespace debond
