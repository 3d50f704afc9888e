// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The contact softening bond of docs/models.md section 4.3 (paper Section 3.2,
// Eqs. 8-18; matrix and interface). While intact it IS the contact. Bilinear:
// elastic with Kn, Ks up to the strength, then the strength falls linearly
// with the accumulated plastic displacement Up and vanishes at Up_max.
// Unloading is elastic with the initial stiffness (plasticity, not damage,
// paper Fig. 6), so it leaves a permanent opening. Each step:
//   1. trial  Fn += Kn dUn,  Fs -= Ks dUs          (Fn > 0 compressive)
//   2. T = max(-Fn, 0),  F = sqrt(T^2 + Fs^2) (Eq. 13),  alpha = atan2(|Fs|, T)
//      Decision (docs/models.md section 4.3): compression never yields, only |Fs| loads the bond.
//   3. F_max = [(1 - 2 alpha/pi) Fnc + (2 alpha/pi) Fsc] (1 - Up/Up_max)  (Eq. 12)
//   4. if F > F_max (Eq. 14): backward-Euler return. The plastic increment is
//      parallel to the *final* force, dUp_n = dUp cos(alpha), dUp_s = dUp
//      sin(alpha) (Eqs. 15-16, associative reading), and the final force is
//      the trial minus the elastic force of that increment:
//        T = T_tr / (1 + Kn mu),  |Fs| = |Fs_tr| / (1 + Ks mu),  mu = dUp / F.
//      With Kmax mu = w / (1 - w) this is one scalar equation in w in [0, 1]
//        r(w) = F(w) - F_max(alpha(w), Up + dUp(w)) = 0,  r(0) > 0,
//      linear in w when Kn = Ks (the first secant step is exact, alpha stays);
//      otherwise alpha turns towards the softer direction and Illinois regula
//      falsi converges in a few steps. If r(1) >= 0 (even all the elastic
//      displacement turned plastic cannot meet the remaining strength) the
//      bond breaks. Up += dUp (Eq. 17).
//   5. Broken when Up reaches Up_max; then the law returns zero force.
//   6. Dissipated work: exactly the area under the softening line,
//      dUp (F_max(Up) + F_max(Up + dUp)) / 2 at the final alpha, so pure
//      tension dissipates Fnc Up_max / 2 = G A and pure shear Fsc Up_max / 2.
// Decision (Up_max from G): Up_max = 2 G / sigma_c with the tensile strength
// (Eq. 9, G_I); one Up_max serves both modes as in the paper, so G_II = tau_c
// Up_max / 2 equals G only when tau_c = sigma_c.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "laws/bond_common.h"
#include "laws/linear_slip.h"
#include "laws/param_keys.h"

namespace debond {

struct SofteningBond {
  static constexpr std::string_view kName = "softening_bond";
  /// While intact the bond replaces the linear contact, compression included.
  static constexpr bool kReplacesContact = true;

  /// Give each of stiffness, strengths and Up_max in exactly one form.
  struct Params {
    Real normalStiffness = 0;  ///< Kn (unit: N/m), > 0; used when modulus == 0
    Real shearStiffness = 0;   ///< Ks (unit: N/m), >= 0; when 0, Ks = Kn / stiffnessRatio
    Real modulus = 0;          ///< Ec (unit: Pa), >= 0; when > 0, Kn = Ec 2 min(Ri,Rj) t / (Ri+Rj)
    Real stiffnessRatio = 1;   ///< kratio = Kn / Ks, > 0
    Real tensileStrength = 0;  ///< Fnc (unit: N), >= 0; or tensileStress
    Real shearStrength = 0;    ///< Fsc (unit: N), >= 0; or shearStress
    Real tensileStress = 0;    ///< sigma_c (unit: Pa), >= 0; Fnc = sigma_c A, A = 2 Rm t (Eq. 10)
    Real shearStress = 0;      ///< tau_c (unit: Pa), >= 0; Fsc = tau_c A
    Real maxPlasticDisp = 0;   ///< Up_max (unit: m), >= 0; or fractureEnergy
    Real fractureEnergy = 0;   ///< G (unit: J/m^2), >= 0; Up_max = 2 G A / Fnc (Eq. 9)

    /// The scenario keys (laws/param_keys.h), in reading and writing order.
    template <class V>
    static void keys(V& v, Params& p) {
      stiffnessKeys(v, p, ParamUnit::Stiffness);
      v.key({.name = "tensile_strength",
             .unit = ParamUnit::Force,
             .hint = "; for a stress use 'tensile_stress'"},
            p.tensileStrength);
      v.key({.name = "tensile_stress", .unit = ParamUnit::Pressure}, p.tensileStress);
      v.exactlyOne("tensile_strength", "tensile_stress");
      v.key({.name = "shear_strength",
             .unit = ParamUnit::Force,
             .hint = "; for a stress use 'shear_stress'"},
            p.shearStrength);
      v.key({.name = "shear_stress", .unit = ParamUnit::Pressure}, p.shearStress);
      v.exactlyOne("shear_strength", "shear_stress");
      v.key({.name = "max_plastic_disp", .unit = ParamUnit::Length}, p.maxPlasticDisp);
      v.key({.name = "fracture_energy", .unit = ParamUnit::EnergyPerArea}, p.fractureEnergy);
      v.exactlyOne("max_plastic_disp", "fracture_energy");
    }

    friend bool operator==(const Params&, const Params&) = default;

    std::vector<std::string> validate() const {
      std::vector<std::string> e;
      const auto exactlyOne = [&e](Real a, Real b, const char* what) {
        if (!(a >= 0) || !(b >= 0))
          e.push_back(std::string("softening_bond: ") + what + " must be >= 0");
        else if ((a > 0) == (b > 0))
          e.push_back(std::string("softening_bond: give exactly one of ") + what);
      };
      exactlyOne(normalStiffness, modulus, "normal stiffness (N/m) or modulus (Pa)");
      exactlyOne(tensileStrength, tensileStress, "tensile strength (N) or tensile stress (Pa)");
      exactlyOne(shearStrength, shearStress, "shear strength (N) or shear stress (Pa)");
      exactlyOne(maxPlasticDisp, fractureEnergy,
                 "max plastic displacement (m) or fracture energy (J/m^2)");
      if (!(shearStiffness >= 0)) e.push_back("softening_bond: shear stiffness must be >= 0");
      if (!(stiffnessRatio > 0)) e.push_back("softening_bond: stiffness ratio must be > 0");
      return e;
    }
  };

  /// Per-bond constants, derived once at installation.
  struct Coeffs {
    Real kn = 0;     ///< Kn (unit: N/m)
    Real ks = 0;     ///< Ks (unit: N/m)
    Real fnc = 0;    ///< tensile strength Fnc (unit: N)
    Real fsc = 0;    ///< shear strength Fsc (unit: N)
    Real upMax = 0;  ///< Up_max (unit: m)
    Real area = 0;   ///< A = 2 Rm t, Rm = (Ri + Rj) / 2 (unit: m^2), Eqs. 10-11
  };

  static Coeffs derive(const Params& p, Real ri, Real rj, Real thickness) {
    Coeffs c;
    c.kn = contactNormalStiffness(
        LinearContactParams{.normalStiffness = p.normalStiffness, .modulus = p.modulus}, ri, rj,
        thickness);
    c.ks = p.shearStiffness > 0 ? p.shearStiffness : c.kn / p.stiffnessRatio;
    c.area = (ri + rj) * thickness;
    setStrengths(p, c);
    return c;
  }

  /// The strengths Fnc, Fsc and Up_max from the parameters and c.area (the
  /// part of derive() the 3D bond shares, softening_bond3.h).
  static void setStrengths(const Params& p, Coeffs& c) {
    c.fnc = p.tensileStress > 0 ? p.tensileStress * c.area : p.tensileStrength;
    c.fsc = p.shearStress > 0 ? p.shearStress * c.area : p.shearStrength;
    // Eq. 9: G = sigma_c Up_max / 2, sigma_c = Fnc / A.
    c.upMax = p.fractureEnergy > 0 ? 2 * p.fractureEnergy * c.area / c.fnc : p.maxPlasticDisp;
  }

  /// Unsoftened strength at force angle alpha in [0, pi/2] (unit: N), Eq. 12.
  static Real modeStrength(const Coeffs& c, Real alpha) {
    const Real w = 2 * alpha / kPi;
    return (1 - w) * c.fnc + w * c.fsc;
  }
  /// Softened strength F_max (unit: N) after plastic displacement up.
  static Real strength(const Coeffs& c, Real alpha, Real up) {
    return modeStrength(c, alpha) * std::max(1 - up / c.upMax, Real(0));
  }
  /// False when the softening line is steeper than the elastic loading in
  /// some mode (Fc / Up_max > K): the bond then snaps back and breaks in one
  /// step, dissipating less than G A. Installation code should warn.
  static bool softensStably(const Coeffs& c) {
    return std::max(c.fnc, c.fsc) < std::min(c.kn, c.ks) * c.upMax;
  }

  static Real strainEnergy(const Coeffs& c, const BondState& s) {
    return 0.5 * s.normal * s.normal / c.kn + 0.5 * s.shear * s.shear / c.ks;
  }

  /// A point of the return path (see the file comment), magnitudes only.
  struct ReturnPoint {
    Real tension = 0;   ///< T (unit: N)
    Real shear = 0;     ///< |Fs| (unit: N)
    Real force = 0;     ///< F (unit: N)
    Real dUp = 0;       ///< plastic increment (unit: m)
    Real alpha = 0;     ///< force angle (unit: rad)
    Real residual = 0;  ///< F - F_max (unit: N)
  };

  static ReturnPoint returnPoint(const Coeffs& c, Real tTrial, Real sTrial, Real up, Real w) {
    const Real kMax = std::max(c.kn, c.ks);
    const Real dn = (1 - w) + w * (c.kn / kMax);  // (1 + Kn mu)(1 - w)
    const Real ds = (1 - w) + w * (c.ks / kMax);  // (1 + Ks mu)(1 - w)
    const Real h = std::hypot(tTrial / dn, sTrial / ds);
    ReturnPoint p;
    p.tension = (1 - w) * tTrial / dn;
    p.shear = (1 - w) * sTrial / ds;
    p.force = (1 - w) * h;
    p.dUp = w * h / kMax;  // = mu F
    p.alpha = std::atan2(sTrial / ds, tTrial / dn);
    p.residual = p.force - modeStrength(c, p.alpha) * (1 - (up + p.dUp) / c.upMax);
    return p;
  }

  /// Energy booked as dissipated at breaking: strain energy at the start of
  /// the step plus the trapezoidal work of the step with zero end force.
  static Real breakRelease(const Coeffs& c, const BondState& s, const ContactFrame& f) {
    const Real work = 0.5 * (s.normal * f.dUn - s.shear * f.dUs);
    return std::max(strainEnergy(c, s) + work, Real(0));
  }

  /// Steps 1-3 up to the cheap strength test: the trial forces and what
  /// the test compares.
  struct Trial {
    Real normal = 0;          ///< trial Fn (unit: N)
    Real shear = 0;           ///< trial Fs (unit: N)
    Real tension = 0;         ///< T = max(-Fn, 0) (unit: N)
    Real shearMagnitude = 0;  ///< |Fs| (unit: N)
    Real force2 = 0;          ///< F^2 (unit: N^2)
    Real weakest = 0;         ///< the weaker softened strength (unit: N)
  };
  static Trial trial(const Coeffs& c, const ContactFrame& f, const BondState& s) {
    Trial t;
    t.normal = s.normal + c.kn * f.dUn;
    t.shear = s.shear - c.ks * f.dUs;
    t.tension = std::max(-t.normal, Real(0));
    t.shearMagnitude = std::abs(t.shear);
    const Real softened = s.plasticDisp > 0 ? std::max(1 - s.plasticDisp / c.upMax, Real(0)) : 1;
    t.weakest = std::min(c.fnc, c.fsc) * softened;
    t.force2 = t.tension * t.tension + t.shearMagnitude * t.shearMagnitude;
    return t;
  }

  /// The cheap elastic test of step(): the trial forces of an intact bond
  /// into `q`, true when they stay below the weaker of the two strengths
  /// (elastic at any force angle; step() then keeps them). Written for lanes
  /// of a vector loop (see ParallelBond::elasticStep); step() calls it first.
  static bool elasticStep(const Coeffs& c, const ContactFrame& f, const BondState& s,
                          FrameForce& q) {
    const Trial t = trial(c, f, s);
    q.normal = t.normal;
    q.shear = t.shear;
    q.moment = 0;
    return t.force2 <= t.weakest * t.weakest;
  }
  /// The state an elastic step leaves.
  static void keepElastic(BondState& s, const FrameForce& q) {
    s.normal = q.normal;
    s.shear = q.shear;
  }

  /// What steps 3-6 decide for a trial past the cheap test.
  enum class Outcome : std::uint8_t {
    Elastic,  ///< below the softened strength at its own angle: keep the trial
    Plastic,  ///< returned to the softened surface: `point`, `dissipated`
    Broken,   ///< the strength is exhausted within this step
  };
  struct Softening {
    Outcome outcome = Outcome::Elastic;
    ReturnPoint point;    ///< the final magnitudes (Plastic)
    Real dissipated = 0;  ///< area under the softening line (Plastic; unit: J)
  };

  /// Steps 3-6 on magnitudes, the whole law but the directions, shared by
  /// the 2D and the 3D bond: the trial's tension T, shear magnitude |Fs|,
  /// F^2 = T^2 + |Fs|^2, and the plastic displacement so far.
  static Softening soften(const Coeffs& c, Real tTrial, Real sTrial, Real force2, Real up) {
    Softening out;
    if (std::sqrt(force2) <= strength(c, std::atan2(sTrial, tTrial), up)) return out;
    // 4. Return to the softened surface: bracket [0, 1], Illinois regula falsi.
    Real a = 0, fa = returnPoint(c, tTrial, sTrial, up, 0).residual;
    Real b = 1;
    ReturnPoint p = returnPoint(c, tTrial, sTrial, up, 1);
    Real fb = p.residual;
    if (fb >= 0) {
      // 5. The strength is exhausted within this step.
      out.outcome = Outcome::Broken;
      return out;
    }
    const Real tol = 1e-13 * std::max(c.fnc, c.fsc);
    for (int it = 0; it < 100 && std::abs(p.residual) > tol && fb != fa; ++it) {
      const Real w = (a * fb - b * fa) / (fb - fa);
      p = returnPoint(c, tTrial, sTrial, up, w);
      if ((p.residual < 0) == (fb < 0)) {
        fa *= 0.5;  // Illinois: halve the stale end so it cannot stall
      } else {
        a = b;
        fa = fb;
      }
      b = w;
      fb = p.residual;
    }
    // 6. Dissipated work: area under the softening line over [Up, Up + dUp].
    out.outcome = Outcome::Plastic;
    out.point = p;
    out.dissipated = 0.5 * p.dUp * (strength(c, p.alpha, up) + p.force);
    return out;
  }

  static BondStepResult step(const Coeffs& c, const ContactFrame& f, BondState& s) {
    BondStepResult r;
    if (s.status == BondStatus::Broken) return r;
    // 1-3. Trial elastic update, resultant, angle and softened strength.
    // Cheap test first (no hypot, no atan2): below the weaker of the two
    // strengths the step is elastic at any force angle.
    FrameForce q;
    if (elasticStep(c, f, s, q)) {
      keepElastic(s, q);
      r.force = q;
      return r;
    }
    const Trial t = trial(c, f, s);
    const Softening soft = soften(c, t.tension, t.shearMagnitude, t.force2, s.plasticDisp);
    if (soft.outcome == Outcome::Elastic) {
      keepElastic(s, q);
      r.force = q;
      return r;
    }
    if (soft.outcome == Outcome::Broken) {
      r.dissipated = breakRelease(c, s, f);
      r.broke = true;
      s.dissipated += r.dissipated;
      clearForces(s);
      s.status = BondStatus::Broken;
      return r;
    }
    const ReturnPoint& p = soft.point;
    r.dissipated = soft.dissipated;
    s.plasticDisp += p.dUp;
    s.dissipated += r.dissipated;
    s.normal = t.tension > 0 ? -p.tension : t.normal;  // compression stays elastic
    s.shear = std::copysign(p.shear, t.shear);
    r.yielded = s.status == BondStatus::Intact;
    s.status = BondStatus::Yielded;
    r.force = {s.normal, s.shear, 0};
    return r;
  }

  /// Translational stiffness the bond adds to each particle: Kn + Ks.
  static Real stiffness(const Coeffs& c) { return c.kn + c.ks; }
  /// Rotational stiffness (unit: N m/rad): a point bond carries no moment.
  static Real rotStiffness(const Coeffs&) { return 0; }
};

}  // namespace debond
