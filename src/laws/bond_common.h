// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What every bond model shares: the per-bond state, the status, the result
// of one step, and the BondModel concept that the generic bond loop relies on.
// A model is one header in laws/ (see contact_bond.h, parallel_bond.h,
// softening_bond.h) plus one line in laws/law_table.h. The 3D models
// (contact_bond3.h, parallel_bond3.h, softening_bond3.h) have their own state
// (BondState3), result and concept (BondModel3), and share brittleStep.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "laws/contact_frame.h"
#include "laws/contact_frame3.h"

namespace debond {

enum class BondStatus : std::uint8_t {
  Intact = 0,   ///< elastic, never yielded
  Yielded = 1,  ///< plastic displacement > 0 (drawn black)
  Broken = 2,   ///< carries nothing; the pair is an ordinary contact again (drawn red)
};

/// Per-bond history, the same fields for every model so that reporting,
/// pictures and checkpoints treat all bonds alike.
struct BondState {
  Real normal = 0;       ///< Fn of the bond (unit: N), > 0 compressive
  Real shear = 0;        ///< Fs of the bond (unit: N)
  Real moment = 0;       ///< bond moment on j (unit: N m)
  Real plasticDisp = 0;  ///< accumulated plastic displacement Up (unit: m)
  Real dissipated = 0;   ///< work dissipated by plasticity so far (unit: J)
  BondStatus status = BondStatus::Intact;
};

/// Per-bond history of a 3D bond (docs/models.md, "3D laws"). The shear
/// force and the bending moment lie in the contact plane of the step that
/// stored them, whose normal is normalDir: the next step carries them to its
/// own plane (contact_frame3.h). The twisting moment is a scalar along n.
struct BondState3 {
  Real normal = 0;       ///< Fn of the bond (unit: N), > 0 compressive
  Vec3 shear;            ///< Fs of the bond, in the plane normal to normalDir (unit: N)
  Real twist = 0;        ///< twisting moment on j along the normal (unit: N m)
  Vec3 bend;             ///< bending moment on j, in the plane (unit: N m)
  Real plasticDisp = 0;  ///< accumulated plastic displacement Up (unit: m)
  Real dissipated = 0;   ///< work dissipated by plasticity so far (unit: J)
  BondStatus status = BondStatus::Intact;
  Vec3 normalDir;  ///< normal of the last step (zero at installation: no history)
};

/// What one step of a bond law reports besides updating its state.
template <class Force>
struct BondStepResultOf {
  Force force;           ///< forces the bond applies this step (zero once broken)
  Real dissipated = 0;   ///< plastic work of this step (unit: J), >= 0
  bool yielded = false;  ///< went from Intact to Yielded during this step
  bool broke = false;    ///< broke during this step
};
using BondStepResult = BondStepResultOf<FrameForce>;
using BondStepResult3 = BondStepResultOf<FrameForce3>;

/// The trial state of one 3D step: the stored vectors carried to the new
/// plane plus the increments, and that plane's normal.
struct BondTrial3 {
  Real normal = 0;  ///< Fn (unit: N)
  Vec3 shear;       ///< Fs (unit: N)
  Real twist = 0;   ///< twisting moment (unit: N m)
  Vec3 bend;        ///< bending moment (unit: N m)
  Vec3 normalDir;   ///< the step's normal n
};

/// The elastic trial forces of a 3D bond with springs kn, ks (unit: N/m):
/// Fn + kn dUn, carry(Fs) - ks dUs; no moment (a model with moments adds them).
inline BondTrial3 trialForces3(Real kn, Real ks, const ContactFrame3& f, const BondState3& s) {
  BondTrial3 q;
  q.normal = s.normal + kn * f.dUn;
  q.shear = carry(f, s.shear) - ks * f.dUs;
  q.normalDir = f.n;
  return q;
}
/// The state a 3D elastic step leaves.
inline void keepTrial(BondState3& s, const BondTrial3& q) {
  s.normal = q.normal;
  s.shear = q.shear;
  s.twist = q.twist;
  s.bend = q.bend;
  s.normalDir = q.normalDir;
}

/// The forces a step's trial applies: itself in 2D; in 3D the moment on j
/// is twist n + bend.
inline const FrameForce& frameForce(const FrameForce& q) { return q; }
inline FrameForce3 frameForce(const BondTrial3& q) {
  return {q.normal, q.shear, q.twist * q.normalDir + q.bend};
}

inline void clearForces(BondState& s) { s.normal = s.shear = s.moment = 0; }
inline void clearForces(BondState3& s) {
  s.normal = 0;
  s.shear = {};
  s.twist = 0;
  s.bend = {};
}

/// The trial and result types that go with a bond state (2D or 3D).
template <class State>
struct BondStateTypes;
template <>
struct BondStateTypes<BondState> {
  using Trial = FrameForce;
  using Result = BondStepResult;
};
template <>
struct BondStateTypes<BondState3> {
  using Trial = BondTrial3;
  using Result = BondStepResult3;
};

/// One step of a brittle bond model M, elastic until its strength test
/// (M::elasticStep) fails, then broken at once with M::breakRelease booked
/// as dissipated: the step of the contact bond and of the parallel bond, in
/// 2D (ContactFrame, BondState) and in 3D (ContactFrame3, BondState3).
template <class M, class Frame, class State>
typename BondStateTypes<State>::Result brittleStep(const typename M::Coeffs& c, const Frame& f,
                                                   State& s) {
  typename BondStateTypes<State>::Result r;
  if (s.status == BondStatus::Broken) return r;
  typename BondStateTypes<State>::Trial q;
  if (M::elasticStep(c, f, s, q)) {
    M::keepElastic(s, q);
    r.force = frameForce(q);
    return r;
  }
  r.dissipated = M::breakRelease(c, s, f);
  r.broke = true;
  s.dissipated += r.dissipated;
  clearForces(s);
  s.status = BondStatus::Broken;
  return r;
}

/// A bond model: plain parameters, per-bond constants derived once at
/// installation from the two radii, and one pure step function.
template <class M>
concept BondModel = requires(const typename M::Params& p, const typename M::Coeffs& c,
                             const ContactFrame& f, BondState& s, Real r) {
  { M::kName } -> std::convertible_to<std::string_view>;
  { M::kReplacesContact } -> std::convertible_to<bool>;
  { p.validate() } -> std::same_as<std::vector<std::string>>;
  { M::derive(p, r, r, r) } -> std::same_as<typename M::Coeffs>;
  { M::step(c, f, s) } -> std::same_as<BondStepResult>;
  { M::strainEnergy(c, s) } -> std::convertible_to<Real>;
  { M::stiffness(c) } -> std::convertible_to<Real>;
};

/// A 3D bond model: as BondModel, with the 3D frame and state, Coeffs
/// derived from the two radii alone (no thickness) and the rotational
/// stiffness for the time step.
template <class M>
concept BondModel3 = requires(const typename M::Params& p, const typename M::Coeffs& c,
                              const ContactFrame3& f, BondState3& s, Real r) {
  { M::kName } -> std::convertible_to<std::string_view>;
  { M::kReplacesContact } -> std::convertible_to<bool>;
  { p.validate() } -> std::same_as<std::vector<std::string>>;
  { M::derive(p, r, r) } -> std::same_as<typename M::Coeffs>;
  { M::step(c, f, s) } -> std::same_as<BondStepResult3>;
  { M::strainEnergy(c, s) } -> std::convertible_to<Real>;
  { M::stiffness(c) } -> std::convertible_to<Real>;
  { M::rotStiffness(c) } -> std::convertible_to<Real>;
};

}  // namespace debond
