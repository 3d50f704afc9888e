// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D parallel bond (docs/models.md, "3D laws"; Potyondy and Cundall
// 2004, PFC3D): the same Params (and scenario keys) as parallel_bond.h, a
// circular cross-section of radius Rb between two spheres:
//   Rb = lambda min(Ri, Rj),  A = pi Rb^2,  I = pi Rb^4 / 4,  J = pi Rb^4 / 2
// (J is the polar moment here; the 2D bond's J is a bending moment of area).
// dtheta = (w_j - w_i) dt splits into twist dtheta_t = (dtheta . n) n and
// bending dtheta_b = dtheta - dtheta_t. After carrying Fs and Mb to the new
// plane (contact_frame3.h):
//   dFn = kn_b A dUn,  dFs = -ks_b A dUs,  dMt = -ks_b J dtheta_t,  dMb = -kn_b I dtheta_b
// Maximum stresses (tension positive), brittle break at either strength:
//   sigma = -Fn / A + beta |Mb| Rb / I,   tau = |Fs| / A + beta |Mt| Rb / J
// with the optional PFC 5 shear strength tau_c = c - sigma_n tan(phi),
// sigma_n = -Fn / A, floored at 0. kn_b = Eb / (Ri + Rj) from a modulus.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include "laws/bond_common.h"
#include "laws/parallel_bond.h"

namespace debond {

struct ParallelBond3 {
  static constexpr std::string_view kName = ParallelBond::kName;
  static constexpr bool kReplacesContact = ParallelBond::kReplacesContact;
  using Params = ParallelBond::Params;

  /// Per-bond constants, the strength tests in force units (no division):
  ///   sigma >= sigma_c  <=>  -Fn + bendArm |Mb| >= tensileForce
  ///   tau >= tau_c      <=>  |Fs| + twistArm |Mt| >= max(shearForce + shearSlope Fn, 0)
  struct Coeffs {
    Real kn = 0;            ///< kn_b A (unit: N/m)
    Real ks = 0;            ///< ks_b A (unit: N/m)
    Real kTwist = 0;        ///< ks_b J (unit: N m/rad), J = pi Rb^4 / 2
    Real kBend = 0;         ///< kn_b I (unit: N m/rad), I = pi Rb^4 / 4
    Real tensileForce = 0;  ///< sigma_c A (unit: N), A = pi Rb^2
    Real bendArm = 0;       ///< beta Rb A / I (unit: 1/m)
    Real twistArm = 0;      ///< beta Rb A / J (unit: 1/m)
    Real shearForce = 0;    ///< c A with a cohesion, else tau_c A (unit: N)
    Real shearSlope = 0;    ///< tan(phi) with a cohesion, else 0
  };

  static Coeffs derive(const Params& p, Real ri, Real rj) {
    Coeffs c;
    const Real knb = ParallelBond::normalStiffnessPerArea(p, ri, rj);
    const Real ksb = ParallelBond::shearStiffnessPerArea(p, knb);
    const Real radius = p.radiusMultiplier * std::min(ri, rj);
    const Real r2 = radius * radius;
    const Real area = kPi * r2;
    const Real bending = 0.25 * kPi * r2 * r2;
    const Real polar = 0.5 * kPi * r2 * r2;
    c.kn = knb * area;
    c.ks = ksb * area;
    c.kTwist = ksb * polar;
    c.kBend = knb * bending;
    c.tensileForce = p.tensileStrength * area;
    c.bendArm = p.momentFactor * radius * area / bending;
    c.twistArm = p.momentFactor * radius * area / polar;
    c.shearForce = ParallelBond::shearStrengthForce(p, area);
    c.shearSlope = ParallelBond::shearStrengthSlope(p);
    return c;
  }

  static Real strainEnergy(const Coeffs& c, const BondState3& s) {
    return 0.5 * (s.normal * s.normal / c.kn + lengthSq(s.shear) / c.ks +
                  s.twist * s.twist / c.kTwist + lengthSq(s.bend) / c.kBend);
  }

  /// Strain energy at the start of the step plus the step's trapezoidal work
  /// with zero end force (as ParallelBond::breakRelease).
  static Real breakRelease(const Coeffs& c, const BondState3& s, const ContactFrame3& f) {
    const Real twistTurn = dot(f.dTheta, f.n);
    const Vec3 bendTurn = f.dTheta - twistTurn * f.n;
    const Real work = 0.5 * (s.normal * f.dUn - dot(carry(f, s.shear), f.dUs) -
                             s.twist * twistTurn - dot(carry(f, s.bend), bendTurn));
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// The trial forces and moments into `q`, true when below both strengths.
  static bool elasticStep(const Coeffs& c, const ContactFrame3& f, const BondState3& s,
                          BondTrial3& q) {
    q = trialForces3(c.kn, c.ks, f, s);
    const Real twistTurn = dot(f.dTheta, f.n);
    q.twist = s.twist - c.kTwist * twistTurn;
    q.bend = carry(f, s.bend) - c.kBend * (f.dTheta - twistTurn * f.n);
    // Both strength tests without a square root: each magnitude against what
    // the rest of its test leaves, compared squared where that is positive:
    //   tensile: bendArm |Mb| >= tensileForce + Fn
    //   shear:   |Fs| >= max(shearForce + shearSlope Fn, 0) - twistArm |Mt|
    const Real tensileRest = c.tensileForce + q.normal;
    const bool tensileFailure =
        tensileRest <= 0 || c.bendArm * c.bendArm * lengthSq(q.bend) >= tensileRest * tensileRest;
    const Real shearRest =
        std::max(c.shearForce + c.shearSlope * q.normal, Real(0)) - c.twistArm * std::abs(q.twist);
    const bool shearFailure = shearRest <= 0 || lengthSq(q.shear) >= shearRest * shearRest;
    return !(tensileFailure | shearFailure);
  }
  static void keepElastic(BondState3& s, const BondTrial3& q) { keepTrial(s, q); }

  static BondStepResult3 step(const Coeffs& c, const ContactFrame3& f, BondState3& s) {
    return brittleStep<ParallelBond3>(c, f, s);
  }

  /// Translational stiffness the bond adds to each particle: (kn_b + ks_b) A.
  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  /// Rotational stiffness (unit: N m/rad): ks_b J + kn_b I, the twist and
  /// the bending spring summed (a bound on either axis). The shear spring's
  /// lever arm (ks R^2) is the caller's, as for contacts.
  static Real rotStiffness(const Coeffs& c) { return c.kTwist + c.kBend; }
};

}  // namespace debond
