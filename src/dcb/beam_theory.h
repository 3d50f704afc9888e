// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Beam theory of the symmetric double cantilever beam (docs/virtual-tests.md section
// 4, target b), the analytic curve the DEM runs are compared with. Two arms
// of modulus E, thickness h and width b (= the out-of-plane thickness t),
// crack length a measured from the load line, total opening delta (both
// arms), force P on each arm:
//   I = b h^3 / 12
//   simple beam theory (arms built in at the crack tip):
//     C(a) = delta / P = 2 a^3 / (3 E I)
//     propagation (LEFM, G = P^2 / (2b) dC/da = P^2 a^2 / (b E I)):
//     P = sqrt(G b E I) / a,   delta = C(a) P,
//     or, eliminating a:  P(delta) = sqrt(2 (G b E I)^(3/2) / (3 E I delta))
//   corrected beam theory (Kanninen 1973: each arm on a Winkler foundation
//   of stiffness k = 2 E_f b / h per unit length ahead of the tip, E_f the
//   modulus of the foundation, lambda = (k / (4 E I))^(1/4)):
//     C(a) = 2 a^3 / (3 E I) [1 + 3/(lambda a) + 3/(lambda a)^2 + 3/(2 (lambda a)^3)]
//     dC/da = 2 (a + 1/lambda)^2 / (E I), so P = sqrt(G b E I) / (a + 1/lambda).
// The root rotation that the correction describes makes the elastic branch
// softer than simple beam theory by about 3/(lambda a) (10 % at a/h = 20),
// while the propagation branch, a curve P(delta) in which a no longer
// appears, is nearly the same in both (the difference is the term
// P / (3 E I lambda^3) in delta, far below a micrometre here).
#pragma once

#include <cmath>

#include "core/vec2.h"

namespace debond {

struct DcbBeamTheory {
  Real modulus = 0;            ///< E of the arms (unit: Pa), > 0
  Real width = 1;              ///< b, the out-of-plane thickness t (unit: m), > 0
  Real armThickness = 0;       ///< h of one arm (unit: m), > 0
  Real fractureEnergy = 0;     ///< G (unit: J/m^2), > 0
  Real foundationModulus = 0;  ///< E_f of the corrected theory (unit: Pa); 0 = modulus

  /// Second moment of one arm, I = b h^3 / 12 (unit: m^4).
  Real inertia() const { return width * armThickness * armThickness * armThickness / 12; }
  Real bendingStiffness() const { return modulus * inertia(); }  ///< E I (unit: N m^2)

  /// Simple beam theory: total opening per unit force (unit: m/N).
  Real compliance(Real a) const { return 2 * a * a * a / (3 * bendingStiffness()); }
  /// Force at which a crack of length a (unit: m) grows (unit: N).
  Real criticalForce(Real a) const {
    return std::sqrt(fractureEnergy * width * bendingStiffness()) / a;
  }
  /// Opening at which a crack of length a grows (unit: m).
  Real criticalOpening(Real a) const { return compliance(a) * criticalForce(a); }
  /// Force on the propagation branch at total opening delta (unit: N).
  Real propagationForce(Real delta) const {
    const Real gbei = fractureEnergy * width * bendingStiffness();
    return std::sqrt(2 * std::pow(gbei, 1.5) / (3 * bendingStiffness() * delta));
  }
  /// Crack length on the propagation branch at total opening delta (unit: m).
  Real propagationCrackLength(Real delta) const {
    return std::sqrt(fractureEnergy * width * bendingStiffness()) / propagationForce(delta);
  }
  /// Force of the analytic curve at opening delta for initial crack a0: the
  /// elastic line up to the critical opening, then the propagation branch.
  Real force(Real delta, Real a0) const {
    return delta <= criticalOpening(a0) ? delta / compliance(a0) : propagationForce(delta);
  }

  /// Kanninen's lambda (unit: 1/m).
  Real lambda() const {
    const Real ef = foundationModulus > 0 ? foundationModulus : modulus;
    const Real k = 2 * ef * width / armThickness;
    return std::pow(k / (4 * bendingStiffness()), 0.25);
  }
  /// Corrected beam theory: total opening per unit force (unit: m/N).
  Real correctedCompliance(Real a) const {
    const Real x = 1 / (lambda() * a);
    return compliance(a) * (1 + 3 * x + 3 * x * x + 1.5 * x * x * x);
  }
  /// Corrected theory: force at which a crack of length a grows (unit: N).
  Real correctedCriticalForce(Real a) const {
    return std::sqrt(fractureEnergy * width * bendingStiffness()) / (a + 1 / lambda());
  }
};

}  // namespace debond
