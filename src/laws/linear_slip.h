// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The unbonded contact of docs/models.md section 3 (paper Eqs. 3-7): a linear
// normal spring active only in compression and an incremental linear shear
// spring capped by Coulomb friction.
//   Fn = Kn Un            (Un > 0; zero force otherwise, history reset)
//   Fs <- Fs - Ks dUs     then |Fs| <= mu Fn
// Stiffness from a contact modulus (PFC5 deformability convention):
//   Kn = Ec A / L, A = 2 min(Ri, Rj) t, L = Ri + Rj, Ks = Kn / kratio.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "laws/contact_frame.h"

namespace debond {

struct LinearContactParams {
  Real normalStiffness = 0;  ///< Kn (unit: N/m), used when modulus == 0
  Real modulus = 0;          ///< Ec (unit: Pa); when > 0, Kn = Ec A / L
  Real stiffnessRatio = 1;   ///< kratio = Kn / Ks, > 0
  Real friction = 0.5;       ///< mu, in [0, 10]

  std::vector<std::string> validate() const {
    std::vector<std::string> e;
    if (normalStiffness < 0) e.push_back("normal stiffness must be >= 0");
    if (modulus < 0) e.push_back("modulus must be >= 0");
    if (!(stiffnessRatio > 0)) e.push_back("stiffness ratio must be > 0");
    if (friction < 0 || friction > 10) e.push_back("friction must be in [0, 10]");
    if (normalStiffness == 0 && modulus == 0) e.push_back("give a stiffness or a modulus");
    return e;
  }
};

/// Kn of the linear contact between radii ri and rj (rj = 0 for a wall: then
/// A = 2 ri t, L = ri... walls use the disc's own radius twice).
inline Real contactNormalStiffness(const LinearContactParams& p, Real ri, Real rj, Real thickness) {
  if (p.modulus <= 0) return p.normalStiffness;
  const Real rbar = std::min(ri, rj);
  return p.modulus * 2 * rbar * thickness / (ri + rj);
}

struct LinearSlipResult {
  FrameForce force;
  Real frictionWork = 0;  ///< energy dissipated by slip this step (unit: J), >= 0
};

/// One step of the linear contact. `shear` is the persistent shear force.
inline LinearSlipResult linearSlip(Real kn, Real ks, Real mu, const ContactFrame& f, Real& shear) {
  LinearSlipResult r;
  if (f.overlap <= 0) {
    shear = 0;
    return r;
  }
  r.force.normal = kn * f.overlap;
  const Real trial = shear - ks * f.dUs;
  const Real limit = mu * r.force.normal;
  if (std::abs(trial) > limit) {
    const Real capped = std::copysign(limit, trial);
    // Work of the step (trapezoidal in the force, as the elastic part is)
    // minus the change of the spring's energy: (Fs_old + Fs_new) times the
    // slip (trial - Fs_new)/Ks, halved. Exact for a spring whose limit
    // moves with Fn, and it also books the energy a falling Fn releases.
    r.frictionWork = 0.5 * (shear + capped) * (trial - capped) / ks;
    shear = capped;
  } else {
    shear = trial;
  }
  r.force.shear = shear;
  return r;
}

/// Energy stored in a linear contact's springs (unit: J).
inline Real linearStrainEnergy(Real kn, Real ks, Real overlap, Real shear) {
  if (overlap <= 0) return 0;
  return 0.5 * kn * overlap * overlap + 0.5 * shear * shear / ks;
}

}  // namespace debond
