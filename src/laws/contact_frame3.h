// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D contact frame (docs/models.md, "3D laws"), the counterpart of
// contact_frame.h for spheres, written once. Every 3D law receives a
// ContactFrame3 and returns a FrameForce3; forceOnJ / momentOnJ / momentOnI
// (overloads of the 2D names) turn it into forces and moments on the bodies.
//
// Conventions (docs/models.md section 1, with the vector cross product):
//   d = x_j - x_i, L = |d|, n = d / L (from i to j)
//   overlap Un = R_i + R_j - L, contact point x_c = x_i + (R_i - Un/2) n
//   v_rel = (v_j + w_j x (x_c - x_j)) - (v_i + w_i x (x_c - x_i))
//   dUn = -(v_rel . n) dt,  dUs = (v_rel - (v_rel . n) n) dt  (a vector in the plane)
//   dtheta = (w_j - w_i) dt
//   F_j = Fn n + Fs (Fs in the contact plane, Fn > 0 compressive), i gets -F_j;
//   M_j += (x_c - x_j) x F_j + M,  M_i += (x_c - x_i) x (-F_j) - M.
// With x_c - x_i = a_i n and x_c - x_j = -a_j n these reduce to
//   v_rel = (v_j - v_i) - (a_j w_j + a_i w_i) x n
//   M_j += M - a_j n x Fs,  M_i += -M - a_i n x Fs.
//
// Carrying stored vectors (the shear force of a contact, the shear force and
// bending moment of a bond) to the new contact plane, by exact rotations:
//   1. tilt: rotate about n_old x n by the angle between n_old and n (its
//      cosine and sine taken from n_old . n and |n_old x n|, no acos);
//   2. spin: rotate about n by dphi, the twist about n of the mean rotation
//      R(wbar dt), wbar = (w_i + w_j) / 2, theta = |wbar| dt:
//        dphi = 2 atan(tan(theta / 2) (wbar . n) / |wbar|)
//      which is (wbar . n) dt to second order in theta. Decision: with it the
//      tilt followed by the spin is exactly R(wbar dt) for a pair turning as
//      a rigid body, at any axis and step (the first-order (wbar . n) dt
//      leaves a direction error of (2 pi)^3 c s^2 / (12 N^2) per turn at N
//      steps, c and s the cosine and sine between the axis and n);
//   3. project onto the plane normal to n (removes round-off; done before
//      the spin, with which it commutes).
// The frame holds the two rotations; carry(f, v) applies them. The caller
// passes the normal it kept from the previous step as n_old. An interaction
// without history (a first contact, a freshly installed bond) passes the zero
// vector (or n itself): the tilt is then the identity.
//
// The frame, the carry and their helpers are forced inline: out of line the
// frame goes through memory, and the hot loops spend a third of their time
// storing and reloading it.
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace debond {

struct ContactFrame3 {
  Vec3 n;         ///< unit normal from i to j
  Vec3 xc;        ///< contact point (unit: m)
  Real armI;      ///< lever arm a_i: x_c - x_i = a_i n (unit: m)
  Real armJ;      ///< lever arm a_j: x_c - x_j = -a_j n (unit: m)
  Real distance;  ///< centre distance L (unit: m)
  Real overlap;   ///< Un = R_i + R_j - L (unit: m), > 0 when overlapping
  Real dUn;       ///< normal displacement increment of this step (unit: m), > 0 closing
  Vec3 dUs;       ///< shear displacement increment, in the contact plane (unit: m)
  Vec3 dTheta;    ///< relative rotation increment (w_j - w_i) dt (unit: rad)
  // The tilt: v -> tiltCos v + tiltSin (a x v) + tiltAlong (a . v) a, a = tiltAxis.
  Vec3 tiltAxis;   ///< a: n_old x n for a tilt under a quarter turn, else the unit axis
  Real tiltCos;    ///< cosine of the tilt angle
  Real tiltSin;    ///< 1 with a = n_old x n, else the sine of the tilt angle (>= 0)
  Real tiltAlong;  ///< 1 / (1 + cos) with a = n_old x n, else 1 - cos
  bool tilt;       ///< false: no tilt (no history, or n_old == n)
  Real spinCos;    ///< cosine of the spin dphi about n
  Real spinSin;    ///< sine of the spin dphi about n
};

/// Forces of one 3D interaction in its contact frame.
struct FrameForce3 {
  Real normal = 0;  ///< Fn (unit: N), > 0 compressive
  Vec3 shear;       ///< Fs (unit: N), in the contact plane, acting on j
  Vec3 moment;      ///< bond moment M on j (unit: N m); -M on i
};

/// A unit vector normal to the unit vector u.
inline Vec3 anyNormalTo(Vec3 u) {
  // Cross with the axis least aligned with u: never near-parallel.
  const Vec3 a = std::abs(u.x) <= std::abs(u.y) && std::abs(u.x) <= std::abs(u.z) ? Vec3{1, 0, 0}
                 : std::abs(u.y) <= std::abs(u.z)                                 ? Vec3{0, 1, 0}
                                                                                  : Vec3{0, 0, 1};
  const Vec3 v = cross(u, a);
  return (1 / length(v)) * v;
}

/// The spin about the unit normal n of the rotation by meanSpin * dt (see
/// the file comment): 2 atan(tan(theta / 2) (meanSpin . n) / |meanSpin|).
inline Real spinAbout(Vec3 n, Vec3 meanSpin, Real dt) {
  const Real w = length(meanSpin);
  if (!(w > 0)) return 0;
  return 2 * std::atan(std::tan(0.5 * w * dt) * (dot(meanSpin, n) / w));
}

/// tan(x), by its series below |x| = 0.01 (the first term left out, 62 x^9 / 2835, is below 3e-18
/// of the value: under a double's rounding): the half angle of a step's spin is far below that in
/// every stable run, and the library tangent costs more than the rest of the carry.
inline Real tanHalfStep(Real x) {
  if (!(std::abs(x) < 0.01)) return std::tan(x);
  const Real x2 = x * x;
  return x * (1 + x2 * (1.0 / 3 + x2 * (2.0 / 15 + x2 * (17.0 / 315))));
}

/// 1 / (1 + x) for |x| < 1e-4 by its series (the first term left out, x^5, is below 1e-20): the
/// normalisation of the spin's half-angle tangent without a division.
inline Real inverseOnePlus(Real x) {
  if (!(std::abs(x) < 1e-4)) return 1 / (1 + x);
  return 1 - x * (1 - x * (1 - x * (1 - x)));
}

/// Fills the frame's tilt (from nOld to f.n) and spin (about f.n by
/// spinAbout(f.n, meanSpin, dt)). nOld zero or equal to f.n: no tilt. Exact
/// for any angle; robust when nOld is (nearly) antiparallel to n (a half
/// turn about an axis normal to nOld, then the projection). The common case
/// (a small spin, a tilt under a quarter turn) takes no square root and no
/// division: the spin's half-angle tangent by its series in |meanSpin|^2
/// (tanHalfStep(x) / |meanSpin| with x = |meanSpin| dt / 2 is an even series
/// in x), the tilt by Rodrigues' formula with the unnormalised axis
/// a = n_old x n, |a| = sin:
///   v -> cos v + a x v + (a . v) a / (1 + cos).
[[gnu::always_inline]] inline void setCarry(ContactFrame3& f, Vec3 nOld, Vec3 meanSpin, Real dt) {
  // The spin about n of spinAbout() through its half-angle tangent t:
  // cos = (1 - t^2) / (1 + t^2), sin = 2 t / (1 + t^2), no atan, cos or sin.
  const Real w2 = lengthSq(meanSpin);
  const Real x2 = 0.25 * w2 * dt * dt;  // the half angle squared
  Real t;
  if (x2 < 1e-4) {
    // tan(x) / x by the series of tanHalfStep (x = |w| dt / 2 < 0.01).
    t = 0.5 * dt * dot(meanSpin, f.n) * (1 + x2 * (1.0 / 3 + x2 * (2.0 / 15 + x2 * (17.0 / 315))));
  } else {
    const Real w = std::sqrt(w2);
    t = std::tan(0.5 * w * dt) * (dot(meanSpin, f.n) / w);
  }
  const Real t2 = t * t;
  const Real inv = inverseOnePlus(t2);
  f.spinCos = (1 - t2) * inv;
  f.spinSin = 2 * t * inv;
  f.tiltAxis = {1, 0, 0};
  f.tiltCos = 1;
  f.tiltSin = 0;
  f.tiltAlong = 0;
  f.tilt = false;
  if (nOld == Vec3{} || nOld == f.n) return;
  const Vec3 axis = cross(nOld, f.n);
  const Real c = dot(nOld, f.n);
  if (c > 0) {
    // Under a quarter turn: 1 + cos is far from zero, and a tilt however
    // small takes its axis from the cross product (the axis's error times
    // the angle stays at round-off).
    if (axis == Vec3{}) return;
    f.tiltAxis = axis;
    f.tiltCos = c;
    f.tiltSin = 1;
    // 1 / (1 + cos) = 0.5 / (1 - q) with q = (1 - cos) / 2 = |n - n_old|^2 / 4
    // (no cancellation); for the small tilts of a step by its series
    // (the first term left out, q^5, below 1e-20): no division.
    const Real q = 0.25 * lengthSq(f.n - nOld);
    f.tiltAlong = q < 1e-4 ? 0.5 * (1 + q * (1 + q * (1 + q * (1 + q)))) : 1 / (1 + c);
    f.tilt = true;
    return;
  }
  const Real s = length(axis);
  const Real h = std::sqrt(s * s + c * c);  // 1 up to round-off; normalises (cos, sin)
  // Near a half turn the axis of a tiny cross product is noise, so any
  // normal to nOld serves.
  if (s > 1e-8 * h) {
    f.tiltAxis = (1 / s) * axis;
    f.tiltCos = c / h;
    f.tiltSin = s / h;
    f.tiltAlong = 1 - f.tiltCos;
    f.tilt = true;
  } else if (c < 0) {
    f.tiltAxis = anyNormalTo((1 / length(nOld)) * nOld);
    f.tiltCos = -1;
    f.tiltSin = 0;
    f.tiltAlong = 2;
    f.tilt = true;
  }
}

/// A stored vector of the interaction carried to this step's contact plane:
/// tilted with the normal, projected onto the plane, spun about the normal
/// (the spin about n commutes with the projection, so it turns the projected
/// vector within the plane). A zero vector stays zero.
[[gnu::always_inline]] inline Vec3 carry(const ContactFrame3& f, Vec3 stored) {
  if (stored == Vec3{}) return {};
  Vec3 v = stored;
  if (f.tilt)
    v = f.tiltCos * v + f.tiltSin * cross(f.tiltAxis, v) +
        (f.tiltAlong * dot(f.tiltAxis, v)) * f.tiltAxis;
  const Vec3 p = v - dot(v, f.n) * f.n;
  if (f.spinSin == 0) return p;
  return f.spinCos * p + f.spinSin * cross(f.n, p);
}

/// Sphere-sphere frame from the centre offset d = x_j - x_i, its length L
/// and 1 / L (0 when L = 0), computed beforehand (a stage forms them for a
/// batch of interactions, where the roots and divisions overlap); otherwise
/// as sphereFrame.
[[gnu::always_inline]] inline ContactFrame3 sphereFrameAt(Vec3 xi, Vec3 d, Real distance,
                                                          Real invDistance, Real ri, Real rj,
                                                          Vec3 vi, Vec3 vj, Vec3 wi, Vec3 wj,
                                                          Real dt, Vec3 nOld) {
  ContactFrame3 f;
  f.distance = distance;
  f.n = distance > 0 ? invDistance * d : Vec3{1, 0, 0};
  f.overlap = ri + rj - f.distance;
  f.armI = ri - 0.5 * f.overlap;
  f.armJ = rj - 0.5 * f.overlap;
  f.xc = xi + f.armI * f.n;
  const Vec3 vrel = (vj - vi) - cross(f.armJ * wj + f.armI * wi, f.n);
  const Real vn = dot(vrel, f.n);
  f.dUn = -vn * dt;
  f.dUs = (vrel - vn * f.n) * dt;
  f.dTheta = (wj - wi) * dt;
  setCarry(f, nOld, 0.5 * (wi + wj), dt);
  return f;
}

/// Sphere-sphere frame. ri, rj radii; vi, vj velocities; wi, wj spins; dt
/// the step; nOld the normal of the previous step (zero: no history).
inline ContactFrame3 sphereFrame(Vec3 xi, Vec3 xj, Real ri, Real rj, Vec3 vi, Vec3 vj, Vec3 wi,
                                 Vec3 wj, Real dt, Vec3 nOld) {
  const Vec3 d = xj - xi;
  const Real distance = length(d);
  return sphereFrameAt(xi, d, distance, distance > 0 ? 1 / distance : 0, ri, rj, vi, vj, wi, wj, dt,
                       nOld);
}

/// Sphere-wall frame: the wall plays i (a point `xw` on the wall moving with
/// velocity `vw`, no radius, no spin) and the sphere plays j. The contact
/// point is the wall point: overlap R - |x_j - xw|, a_i = 0, a_j = |x_j - xw|.
/// The mean spin is half the sphere's (the wall does not turn).
[[gnu::always_inline]] inline ContactFrame3 makeWallFrame3(Vec3 xw, Vec3 vw, Vec3 xj, Real rj,
                                                           Vec3 vj, Vec3 wj, Real dt, Vec3 nOld) {
  ContactFrame3 f;
  const Vec3 d = xj - xw;
  f.distance = length(d);
  f.n = f.distance > 0 ? (1 / f.distance) * d : Vec3{0, 0, 1};
  f.overlap = rj - f.distance;
  f.xc = xw;
  f.armI = 0;
  f.armJ = f.distance;
  const Vec3 vrel = (vj - vw) - cross(f.armJ * wj, f.n);
  const Real vn = dot(vrel, f.n);
  f.dUn = -vn * dt;
  f.dUs = (vrel - vn * f.n) * dt;
  f.dTheta = wj * dt;
  setCarry(f, nOld, 0.5 * wj, dt);
  return f;
}

/// Force that j receives, in world axes: Fn n + Fs.
inline Vec3 forceOnJ(const ContactFrame3& f, const FrameForce3& q) {
  return q.normal * f.n + q.shear;
}

/// Moments of one interaction on j and on i (docs/models.md section 1):
/// the bond moment plus the lever arm of the shear force about each centre.
inline Vec3 momentOnJ(const ContactFrame3& f, const FrameForce3& q) {
  return q.moment - f.armJ * cross(f.n, q.shear);
}
inline Vec3 momentOnI(const ContactFrame3& f, const FrameForce3& q) {
  return -q.moment - f.armI * cross(f.n, q.shear);
}

}  // namespace debond
