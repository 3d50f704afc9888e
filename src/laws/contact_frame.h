// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The contact frame of docs/models.md section 1, written once. Every law (linear
// contact, every bond model, disc-wall contacts) receives a ContactFrame and
// returns forces in it (normal, shear, moment); `applyInteraction` turns them
// into forces and moments on the two bodies. Nothing else in the code computes
// a normal, a tangent or a relative displacement.
//
// Conventions (docs/models.md section 1):
//   d = x_j - x_i, L = |d|, n = d / L (from i to j), s = (-n_y, n_x)
//   overlap Un = R_i + R_j - L  (> 0 when the discs overlap)
//   contact point x_c = x_i + (R_i - Un/2) n
//   v_rel = (v_j + w_j x (x_c - x_j)) - (v_i + w_i x (x_c - x_i))
//   dUs = (v_rel . s) dt,  dUn = -(v_rel . n) dt,  dtheta = (w_j - w_i) dt
//   normal force Fn > 0 is compressive; j receives F_j = Fn n + Fs s, i gets -F_j;
//   M_j += (x_c - x_j) x F_j + M_b,  M_i += (x_c - x_i) x (-F_j) - M_b.
// The contact point lies on the normal line: x_c - x_i = a_i n and
// x_c - x_j = -a_j n with lever arms a_i = R_i - Un/2, a_j = R_j - Un/2. The
// formulas above then reduce (exactly, in real arithmetic) to the forms the
// code evaluates, with fewer operations in the inner loops:
//   v_rel = (v_j - v_i) - (w_j a_j + w_i a_i) s
//   M_j += -a_j Fs + M_b,  M_i += -a_i Fs - M_b.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/vec2.h"

namespace debond {

struct ContactFrame {
  Vec2 n;         ///< unit normal from i to j
  Vec2 s;         ///< unit tangent, perp(n)
  Vec2 xc;        ///< contact point (unit: m)
  Real armI;      ///< lever arm a_i: x_c - x_i = a_i n (unit: m)
  Real armJ;      ///< lever arm a_j: x_c - x_j = -a_j n (unit: m)
  Real distance;  ///< centre distance L (unit: m)
  Real overlap;   ///< Un = R_i + R_j - L (unit: m), > 0 when overlapping
  Real dUn;       ///< normal displacement increment of this step (unit: m), > 0 closing
  Real dUs;       ///< shear displacement increment of this step (unit: m)
  Real dTheta;    ///< relative rotation increment w_j - w_i times dt (unit: rad)
};

/// Forces of one interaction in its contact frame.
struct FrameForce {
  Real normal = 0;  ///< Fn (unit: N), > 0 compressive
  Real shear = 0;   ///< Fs (unit: N), along s, acting on j
  Real moment = 0;  ///< bond moment M_b on j (unit: N m); -M_b on i
};

/// The disc-disc frame from the centre offset d = x_j - x_i and the velocity
/// difference dv = v_j - v_i: everything but the contact point. The one
/// place the disc-disc formulas are written; makeFrame and makeFrames use it.
inline ContactFrame discFrame(Vec2 d, Real ri, Real rj, Vec2 dv, Spin wi, Spin wj, Real dt) {
  ContactFrame f;
  f.distance = length(d);
  f.n = f.distance > 0 ? (1 / f.distance) * d : Vec2{1, 0};
  f.s = perp(f.n);
  f.overlap = ri + rj - f.distance;
  f.armI = ri - 0.5 * f.overlap;
  f.armJ = rj - 0.5 * f.overlap;
  f.dUs = (dot(dv, f.s) - (wj * f.armJ + wi * f.armI)) * dt;
  f.dUn = -dot(dv, f.n) * dt;
  f.dTheta = (wj - wi) * dt;
  return f;
}

/// Disc-disc frame. ri, rj radii; vi, vj velocities; wi, wj spins; dt the step.
inline ContactFrame makeFrame(Vec2 xi, Vec2 xj, Real ri, Real rj, Vec2 vi, Vec2 vj, Spin wi,
                              Spin wj, Real dt) {
  ContactFrame f = discFrame(xj - xi, ri, rj, vj - vi, wi, wj, dt);
  f.xc = xi + f.armI * f.n;
  return f;
}

/// Frames of a run of disc pairs as structure-of-arrays, filled by one loop
/// (makeFrames) before the laws run pair by pair: the independent square
/// roots and divisions overlap instead of heading each law's chain of
/// dependent operations. The loop is written for the vectoriser (omp simd);
/// where the target's tuning declines gathers (GCC for AMD cores) it stays
/// scalar. Same formulas, same operations and so the same bits as
/// makeFrame, except that the contact point is not formed (no law needs it;
/// frame() sets it to NaN).
template <std::size_t N>
struct FrameBatch {
  static constexpr std::size_t kSize = N;
  alignas(64) Real nx[N], ny[N], distance[N], overlap[N], armI[N], armJ[N], dUn[N], dUs[N],
      dTheta[N];

  ContactFrame frame(std::size_t k) const {
    ContactFrame f;
    f.n = {nx[k], ny[k]};
    f.s = perp(f.n);
    f.xc = {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::quiet_NaN()};
    f.armI = armI[k];
    f.armJ = armJ[k];
    f.distance = distance[k];
    f.overlap = overlap[k];
    f.dUn = dUn[k];
    f.dUs = dUs[k];
    f.dTheta = dTheta[k];
    return f;
  }
};

/// Fill `out` with the frames of pairs (pi[k], pj[k]), k < count <= N.
template <std::size_t N>
void makeFrames(FrameBatch<N>& out, std::size_t count, const std::uint32_t* pi,
                const std::uint32_t* pj, const Vec2* pos, const Real* radius, const Vec2* vel,
                const Spin* spin, Real dt) {
  // Vec2 arrays read as interleaved scalars: a vectoriser gathers plain
  // doubles more readily than struct members.
  const Real* x = &pos[0].x;
  const Real* v = &vel[0].x;
#pragma omp simd
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = pi[k], j = pj[k];
    const ContactFrame f =
        discFrame({x[2 * j] - x[2 * i], x[2 * j + 1] - x[2 * i + 1]}, radius[i], radius[j],
                  {v[2 * j] - v[2 * i], v[2 * j + 1] - v[2 * i + 1]}, spin[i], spin[j], dt);
    out.nx[k] = f.n.x;
    out.ny[k] = f.n.y;
    out.distance[k] = f.distance;
    out.overlap[k] = f.overlap;
    out.armI[k] = f.armI;
    out.armJ[k] = f.armJ;
    out.dUn[k] = f.dUn;
    out.dUs[k] = f.dUs;
    out.dTheta[k] = f.dTheta;
  }
}

/// Disc-wall frame: the wall plays i (a point `xw` on the wall moving with
/// velocity `vw`, no radius, no spin) and the disc plays j. The contact point
/// is the wall point: the disc's overlap is R - |x_j - xw|.
inline ContactFrame makeWallFrame(Vec2 xw, Vec2 vw, Vec2 xj, Real rj, Vec2 vj, Spin wj, Real dt) {
  ContactFrame f;
  const Vec2 d = xj - xw;
  f.distance = length(d);
  f.n = f.distance > 0 ? (1 / f.distance) * d : Vec2{0, 1};
  f.s = perp(f.n);
  f.overlap = rj - f.distance;
  f.xc = xw;
  f.armI = 0;
  f.armJ = f.distance;
  const Vec2 dv = vj - vw;
  f.dUs = (dot(dv, f.s) - wj * f.armJ) * dt;
  f.dUn = -dot(dv, f.n) * dt;
  f.dTheta = wj * dt;
  return f;
}

/// Force that j receives, in world axes.
inline Vec2 forceOnJ(const ContactFrame& f, const FrameForce& q) {
  return q.normal * f.n + q.shear * f.s;
}

/// Moments of one interaction on i and j (docs/models.md section 1): only the
/// shear force has a lever arm about either centre.
inline Spin momentOnJ(const ContactFrame& f, const FrameForce& q) {
  return q.moment - f.armJ * q.shear;
}
inline Spin momentOnI(const ContactFrame& f, const FrameForce& q) {
  return -q.moment - f.armI * q.shear;
}

}  // namespace debond
