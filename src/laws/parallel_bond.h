// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The parallel bond of docs/models.md section 4.2 (Potyondy and Cundall 2004; the
// fibre): a finite elastic beam of cement between two discs that acts beside
// the linear contact (which the engine keeps evaluating) and carries force and
// moment. Geometry in 2D for thickness t:
//   Rb = lambda min(Ri, Rj),  A = 2 Rb t,  J = (2/3) Rb^3 t
// Incremental springs (kn_b, ks_b are stiffnesses per unit area, Pa/m):
//   dFn = kn_b A dUn,  dFs = -ks_b A dUs,  dM = -kn_b J dtheta
// Maximum stresses at the bond periphery (tension positive):
//   sigma = tension / A + beta |M| Rb / J,   tension = -Fn
//   tau   = |Fs| / A
// Brittle: the bond breaks, force and moment vanish, when sigma >= sigma_c or
// tau >= tau_c. Optional PFC 5 shear strength tau_c = c - sigma_n tan(phi)
// with sigma_n = tension / A, floored at tau_c = 0.
// Decision (stiffness from a modulus): kn_b = Eb / (Ri + Rj), so that
// kn_b A = Eb A / L with L = Ri + Rj, the deformability convention of section
// 3; ks_b = kn_b / kratio. The moment uses beta = 1 by default (PFC 3/4).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "laws/bond_common.h"
#include "laws/param_keys.h"

namespace debond {

struct ParallelBond {
  static constexpr std::string_view kName = "parallel_bond";
  /// Acts in parallel with the linear contact, which stays active.
  static constexpr bool kReplacesContact = false;

  struct Params {
    Real normalStiffness = 0;   ///< kn_b (unit: Pa/m), > 0; used when modulus == 0
    Real shearStiffness = 0;    ///< ks_b (unit: Pa/m), >= 0; when 0, ks_b = kn_b / stiffnessRatio
    Real modulus = 0;           ///< Eb (unit: Pa), >= 0; when > 0, kn_b = Eb / (Ri + Rj)
    Real stiffnessRatio = 1;    ///< kratio = kn_b / ks_b, > 0
    Real tensileStrength = 0;   ///< sigma_c (unit: Pa), > 0
    Real shearStrength = 0;     ///< tau_c (unit: Pa), > 0; used when cohesion == 0
    Real cohesion = 0;          ///< c (unit: Pa), >= 0; when > 0, tau_c = c - sigma_n tan(phi)
    Real frictionAngle = 0;     ///< phi (unit: rad), in [0, pi/2); with cohesion only
    Real radiusMultiplier = 1;  ///< lambda (no unit), > 0: Rb = lambda min(Ri, Rj)
    Real momentFactor = 1;      ///< beta (no unit), in [0, 1]: moment's share of sigma

    /// The scenario keys (laws/param_keys.h), in reading and writing order.
    template <class V>
    static void keys(V& v, Params& p) {
      stiffnessKeys(v, p, ParamUnit::StiffnessPerArea);
      constexpr std::string_view stresses = "; parallel_bond strengths are stresses";
      v.key({"tensile_strength", ParamUnit::Pressure, ParamRange::positive(), ParamNeed::Required,
             stresses},
            p.tensileStrength);
      v.key({.name = "shear_strength", .unit = ParamUnit::Pressure, .hint = stresses},
            p.shearStrength);
      v.key({.name = "cohesion", .unit = ParamUnit::Pressure}, p.cohesion);
      v.exactlyOne("shear_strength", "cohesion");
      v.key({.name = "friction_angle_deg",
             .unit = ParamUnit::AngleDeg,
             .range = ParamRange::between(0, kPi / 2, false, true)},
            p.frictionAngle);
      v.needs("friction_angle_deg", "cohesion", "it sets tau_c = c - sigma_n tan(phi)");
      v.key({.name = "radius_multiplier", .range = ParamRange::positive(), .symbol = "lambda"},
            p.radiusMultiplier);
      v.key({.name = "moment_factor",
             .range = ParamRange::between(0, 1, false, false),
             .symbol = "beta"},
            p.momentFactor);
    }

    friend bool operator==(const Params&, const Params&) = default;

    std::vector<std::string> validate() const {
      std::vector<std::string> e;
      if (!(normalStiffness >= 0)) e.push_back("parallel_bond: normal stiffness must be >= 0");
      if (!(shearStiffness >= 0)) e.push_back("parallel_bond: shear stiffness must be >= 0");
      if (!(modulus >= 0)) e.push_back("parallel_bond: modulus must be >= 0");
      if (normalStiffness == 0 && modulus == 0)
        e.push_back("parallel_bond: give a normal stiffness (Pa/m) or a modulus (Pa)");
      if (normalStiffness > 0 && modulus > 0)
        e.push_back("parallel_bond: give a normal stiffness or a modulus, not both");
      if (!(stiffnessRatio > 0)) e.push_back("parallel_bond: stiffness ratio must be > 0");
      if (!(tensileStrength > 0)) e.push_back("parallel_bond: tensile strength (Pa) must be > 0");
      if (!(cohesion >= 0)) e.push_back("parallel_bond: cohesion must be >= 0");
      if (cohesion == 0 && !(shearStrength > 0))
        e.push_back("parallel_bond: give a shear strength (Pa) or a cohesion (Pa)");
      if (cohesion > 0 && shearStrength > 0)
        e.push_back("parallel_bond: give a shear strength or a cohesion, not both");
      if (!(frictionAngle >= 0 && frictionAngle < kPi / 2))
        e.push_back("parallel_bond: friction angle must be in [0, pi/2) rad");
      if (!(radiusMultiplier > 0)) e.push_back("parallel_bond: radius multiplier must be > 0");
      if (!(momentFactor >= 0 && momentFactor <= 1))
        e.push_back("parallel_bond: moment factor must be in [0, 1]");
      return e;
    }
  };

  /// Per-bond constants, derived once at installation: only what the step
  /// reads (one 64-byte line per bond), the strength test in force units so
  /// that the step needs no division:
  ///   sigma >= sigma_c  <=>  -Fn + momentArm |M| >= tensileForce,
  ///   tau >= c - sigma tan(phi) (or tau_c)  <=>  |Fs| >= max(shearForce + shearSlope Fn, 0).
  struct alignas(64) Coeffs {
    Real kn = 0;            ///< kn_b A (unit: N/m)
    Real ks = 0;            ///< ks_b A (unit: N/m)
    Real kRot = 0;          ///< kn_b J (unit: N m/rad), J = (2/3) Rb^3 t
    Real tensileForce = 0;  ///< sigma_c A (unit: N), A = 2 Rb t
    Real momentArm = 0;     ///< beta Rb A / J (unit: 1/m)
    Real shearForce = 0;    ///< c A with a cohesion, else tau_c A (unit: N)
    Real shearSlope = 0;    ///< tan(phi) with a cohesion, else 0
  };
  static_assert(sizeof(Coeffs) == 64);

  /// kn_b (unit: Pa/m) of a bond between radii ri and rj: Eb / (Ri + Rj)
  /// from a modulus. Shared with the 3D bond (parallel_bond3.h).
  static Real normalStiffnessPerArea(const Params& p, Real ri, Real rj) {
    return p.modulus > 0 ? p.modulus / (ri + rj) : p.normalStiffness;
  }
  /// ks_b (unit: Pa/m) given kn_b.
  static Real shearStiffnessPerArea(const Params& p, Real knb) {
    return p.shearStiffness > 0 ? p.shearStiffness : knb / p.stiffnessRatio;
  }
  /// The shear strength test's force c A (or tau_c A) and slope tan(phi)
  /// (or 0) for a bond of cross-section `area`: |Fs| >= max(force + slope Fn, 0).
  static Real shearStrengthForce(const Params& p, Real area) {
    // PFC 5: tau_c = c - sigma_n tan(phi) with sigma_n = -Fn / A (tension
    // positive), so tau_c A = c A + Fn tan(phi).
    return p.cohesion > 0 ? p.cohesion * area : p.shearStrength * area;
  }
  static Real shearStrengthSlope(const Params& p) {
    return p.cohesion > 0 ? std::tan(p.frictionAngle) : 0;
  }

  static Coeffs derive(const Params& p, Real ri, Real rj, Real thickness) {
    Coeffs c;
    const Real knb = normalStiffnessPerArea(p, ri, rj);
    const Real ksb = shearStiffnessPerArea(p, knb);
    const Real radius = p.radiusMultiplier * std::min(ri, rj);
    const Real area = 2 * radius * thickness;
    const Real inertia = (2.0 / 3.0) * radius * radius * radius * thickness;
    c.kn = knb * area;
    c.ks = ksb * area;
    c.kRot = knb * inertia;
    c.tensileForce = p.tensileStrength * area;
    c.momentArm = p.momentFactor * radius * area / inertia;
    c.shearForce = shearStrengthForce(p, area);
    c.shearSlope = shearStrengthSlope(p);
    return c;
  }

  static Real strainEnergy(const Coeffs& c, const BondState& s) {
    return 0.5 *
           (s.normal * s.normal / c.kn + s.shear * s.shear / c.ks + s.moment * s.moment / c.kRot);
  }

  /// Energy booked as dissipated at breaking: strain energy at the start of
  /// the step plus the trapezoidal work of the step with zero end force, so
  /// that work = d(strain energy) + dissipated holds for every step.
  static Real breakRelease(const Coeffs& c, const BondState& s, const ContactFrame& f) {
    const Real work = 0.5 * (s.normal * f.dUn - s.shear * f.dUs - s.moment * f.dTheta);
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// The elastic part of step(): the trial forces of an intact bond into
  /// `q`, true when they stay below both strengths (step() then keeps them).
  /// Written for lanes of a vector loop (no branch, no store): the bond
  /// stage evaluates it over runs of bonds and finishes the others with
  /// step(), which calls it first, so both paths do the same operations.
  static bool elasticStep(const Coeffs& c, const ContactFrame& f, const BondState& s,
                          FrameForce& q) {
    q.normal = s.normal + c.kn * f.dUn;
    q.shear = s.shear - c.ks * f.dUs;
    q.moment = s.moment - c.kRot * f.dTheta;
    const bool tensileFailure = -q.normal + c.momentArm * std::abs(q.moment) >= c.tensileForce;
    const bool shearFailure =
        std::abs(q.shear) >= std::max(c.shearForce + c.shearSlope * q.normal, Real(0));
    return !(tensileFailure | shearFailure);
  }
  /// The state an elastic step leaves.
  static void keepElastic(BondState& s, const FrameForce& q) {
    s.normal = q.normal;
    s.shear = q.shear;
    s.moment = q.moment;
  }

  static BondStepResult step(const Coeffs& c, const ContactFrame& f, BondState& s) {
    return brittleStep<ParallelBond>(c, f, s);
  }

  /// Translational stiffness the bond adds to each particle: (kn_b + ks_b) A.
  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  /// Rotational stiffness (unit: N m/rad): kn_b J.
  static Real rotStiffness(const Coeffs& c) { return c.kRot; }
};

}  // namespace debond
