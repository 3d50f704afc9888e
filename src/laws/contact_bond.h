// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The contact bond of docs/models.md section 4.1 (PFC's point bond): while intact
// it IS the contact. The linear springs of section 3 act in compression and in
// tension, there is no slip and no moment, and the bond breaks (brittle) when
// the tension or the shear force reaches its strength:
//   Fn <- Fn + Kn dUn        (Fn > 0 compressive, dUn > 0 closing)
//   Fs <- Fs - Ks dUs
//   breaks when  tension = -Fn >= Fnc   or   |Fs| >= Fsc   (strengths in N)
// Stiffness as in section 3: direct Kn, or Kn = Ec 2 min(Ri, Rj) t / (Ri + Rj);
// Ks = Kn / kratio unless given. The bond is created with zero force at the
// current separation, so the springs are incremental; f.overlap is not used.
// Once broken the law returns zero force and the engine falls back to
// linear_slip (section 4). Energy booked at breaking: see breakRelease().
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "laws/bond_common.h"
#include "laws/linear_slip.h"
#include "laws/param_keys.h"

namespace debond {

struct ContactBond {
  static constexpr std::string_view kName = "contact_bond";
  /// While intact the bond replaces the linear contact, compression included.
  static constexpr bool kReplacesContact = true;

  struct Params {
    Real normalStiffness = 0;  ///< Kn (unit: N/m), > 0; used when modulus == 0
    Real shearStiffness = 0;   ///< Ks (unit: N/m), >= 0; when 0, Ks = Kn / stiffnessRatio
    Real modulus = 0;          ///< Ec (unit: Pa), >= 0; when > 0, Kn = Ec 2 min(Ri,Rj) t / (Ri+Rj)
    Real stiffnessRatio = 1;   ///< kratio = Kn / Ks, > 0
    Real tensileStrength = 0;  ///< Fnc (unit: N), > 0
    Real shearStrength = 0;    ///< Fsc (unit: N), > 0

    /// The scenario keys (laws/param_keys.h), in reading and writing order.
    template <class V>
    static void keys(V& v, Params& p) {
      stiffnessKeys(v, p, ParamUnit::Stiffness);
      const ParamRange positive = ParamRange::positive();
      v.key({"tensile_strength", ParamUnit::Force, positive, ParamNeed::Required},
            p.tensileStrength);
      v.key({"shear_strength", ParamUnit::Force, positive, ParamNeed::Required}, p.shearStrength);
    }

    friend bool operator==(const Params&, const Params&) = default;

    std::vector<std::string> validate() const {
      std::vector<std::string> e;
      if (!(normalStiffness >= 0)) e.push_back("contact_bond: normal stiffness must be >= 0");
      if (!(shearStiffness >= 0)) e.push_back("contact_bond: shear stiffness must be >= 0");
      if (!(modulus >= 0)) e.push_back("contact_bond: modulus must be >= 0");
      if (normalStiffness == 0 && modulus == 0)
        e.push_back("contact_bond: give a normal stiffness or a modulus");
      if (normalStiffness > 0 && modulus > 0)
        e.push_back("contact_bond: give a normal stiffness or a modulus, not both");
      if (!(stiffnessRatio > 0)) e.push_back("contact_bond: stiffness ratio must be > 0");
      if (!(tensileStrength > 0)) e.push_back("contact_bond: tensile strength (N) must be > 0");
      if (!(shearStrength > 0)) e.push_back("contact_bond: shear strength (N) must be > 0");
      return e;
    }
  };

  /// Per-bond constants, derived once at installation.
  struct Coeffs {
    Real kn = 0;   ///< Kn (unit: N/m)
    Real ks = 0;   ///< Ks (unit: N/m)
    Real fnc = 0;  ///< tensile strength Fnc (unit: N)
    Real fsc = 0;  ///< shear strength Fsc (unit: N)
  };

  static Coeffs derive(const Params& p, Real ri, Real rj, Real thickness) {
    Coeffs c;
    // One definition of the modulus form: the one of the linear contact.
    c.kn = contactNormalStiffness(
        LinearContactParams{.normalStiffness = p.normalStiffness, .modulus = p.modulus}, ri, rj,
        thickness);
    c.ks = p.shearStiffness > 0 ? p.shearStiffness : c.kn / p.stiffnessRatio;
    c.fnc = p.tensileStrength;
    c.fsc = p.shearStrength;
    return c;
  }

  static Real strainEnergy(const Coeffs& c, const BondState& s) {
    return 0.5 * s.normal * s.normal / c.kn + 0.5 * s.shear * s.shear / c.ks;
  }

  /// Energy booked as dissipated when the bond breaks during a step: the
  /// strain energy held at the start of the step plus the trapezoidal work of
  /// the step with the zero end force, so that the per-step balance
  /// work = d(strain energy) + dissipated stays exact (docs/models.md section 4.3, item 6).
  static Real breakRelease(const Coeffs& c, const BondState& s, const ContactFrame& f) {
    const Real work = 0.5 * (s.normal * f.dUn - s.shear * f.dUs);
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// The elastic part of step(): the trial forces of an intact bond into
  /// `q`, true when they stay below both strengths (step() then keeps them).
  /// Written for lanes of a vector loop (see ParallelBond::elasticStep).
  static bool elasticStep(const Coeffs& c, const ContactFrame& f, const BondState& s,
                          FrameForce& q) {
    q.normal = s.normal + c.kn * f.dUn;
    q.shear = s.shear - c.ks * f.dUs;
    q.moment = 0;
    const Real tension = -q.normal;
    return !((tension >= c.fnc) | (std::abs(q.shear) >= c.fsc));
  }
  /// The state an elastic step leaves.
  static void keepElastic(BondState& s, const FrameForce& q) {
    s.normal = q.normal;
    s.shear = q.shear;
  }

  static BondStepResult step(const Coeffs& c, const ContactFrame& f, BondState& s) {
    return brittleStep<ContactBond>(c, f, s);
  }

  /// Translational stiffness the bond adds to each of its particles (dt estimate).
  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  /// Rotational stiffness (unit: N m/rad): a point bond carries no moment.
  static Real rotStiffness(const Coeffs&) { return 0; }
};

}  // namespace debond
