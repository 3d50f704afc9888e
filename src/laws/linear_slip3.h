// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The unbonded 3D contact (docs/models.md, "3D laws"): linear_slip.h with a
// vector shear force. Parameters are LinearContactParams, as in 2D.
//   Fn = Kn Un                           (Un > 0; zero force otherwise, history reset)
//   Fs <- carry(Fs) - Ks dUs             then |Fs| <= mu Fn (Fs scaled along itself)
// Stiffness from a contact modulus (PFC convention in 3D):
//   Kn = Ec pi Rbar^2 / L, Rbar = min(Ri, Rj), L = Ri + Rj   (equal spheres: pi Ec R / 2)
//   sphere-wall: Rbar = R, L = R                              (Kn = pi Ec R)
// The caller keeps f.n as the next step's n_old (contact_frame3.h).
#pragma once

#include <algorithm>
#include <cmath>

#include "laws/contact_frame3.h"
#include "laws/linear_slip.h"

namespace debond {

/// Kn of the linear contact between spheres of radii ri and rj.
inline Real contactNormalStiffness3(const LinearContactParams& p, Real ri, Real rj) {
  if (p.modulus <= 0) return p.normalStiffness;
  const Real rbar = std::min(ri, rj);
  return p.modulus * kPi * rbar * rbar / (ri + rj);
}

/// Kn of a sphere-wall contact with the modulus form: Rbar = L = r.
inline Real wallContactNormalStiffness3(const LinearContactParams& p, Real r) {
  if (p.modulus <= 0) return p.normalStiffness;
  return p.modulus * kPi * r;
}

struct LinearSlipResult3 {
  FrameForce3 force;
  Real frictionWork = 0;  ///< energy dissipated by slip this step (unit: J)
};

/// One step of the 3D linear contact. `shear` is the persistent shear force
/// (in the previous step's plane; carried here).
inline LinearSlipResult3 linearSlip3(Real kn, Real ks, Real mu, const ContactFrame3& f,
                                     Vec3& shear) {
  LinearSlipResult3 r;
  if (f.overlap <= 0) {
    shear = {};
    return r;
  }
  r.force.normal = kn * f.overlap;
  const Vec3 old = carry(f, shear);
  const Vec3 trial = old - ks * f.dUs;
  const Real limit = mu * r.force.normal;
  // The magnitude (a square root) only when the contact slips.
  if (lengthSq(trial) > limit * limit) {
    const Vec3 capped = (limit / length(trial)) * trial;
    // As in 2D: the step's trapezoidal work minus the change of the spring's
    // energy, (F_old + F_new) . slip / 2 with slip = (trial - F_new) / Ks
    // (along the trial force). In 2D this is the scalar formula of
    // linearSlip; here it closes the per-step energy balance exactly too.
    r.frictionWork = 0.5 * dot(old + capped, trial - capped) / ks;
    shear = capped;
  } else {
    shear = trial;
  }
  r.force.shear = shear;
  return r;
}

/// Energy stored in a 3D linear contact's springs (unit: J).
inline Real linearStrainEnergy3(Real kn, Real ks, Real overlap, Vec3 shear) {
  if (overlap <= 0) return 0;
  return 0.5 * kn * overlap * overlap + 0.5 * lengthSq(shear) / ks;
}

}  // namespace debond
