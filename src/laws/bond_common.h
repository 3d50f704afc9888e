// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What every bond model shares: the per-bond state, the status, the result
// of one step, and the BondModel concept that the generic bond loop relies on.
// A model is one header in laws/ (see contact_bond.h, parallel_bond.h,
// softening_bond.h) plus one line in laws/law_table.h.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "laws/contact_frame.h"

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

/// What one step of a bond law reports besides updating its state.
struct BondStepResult {
  FrameForce force;      ///< forces the bond applies this step (zero once broken)
  Real dissipated = 0;   ///< plastic work of this step (unit: J), >= 0
  bool yielded = false;  ///< went from Intact to Yielded during this step
  bool broke = false;    ///< broke during this step
};

/// One step of a brittle bond model M, elastic until its strength test
/// (M::elasticStep) fails, then broken at once with M::breakRelease booked
/// as dissipated: the step of the contact bond and of the parallel bond.
template <class M>
BondStepResult brittleStep(const typename M::Coeffs& c, const ContactFrame& f, BondState& s) {
  BondStepResult r;
  if (s.status == BondStatus::Broken) return r;
  FrameForce q;
  if (M::elasticStep(c, f, s, q)) {
    M::keepElastic(s, q);
    r.force = q;
    return r;
  }
  r.dissipated = M::breakRelease(c, s, f);
  r.broke = true;
  s.dissipated += r.dissipated;
  s.normal = s.shear = s.moment = 0;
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

}  // namespace debond
