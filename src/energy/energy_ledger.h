// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The energy ledger: what went into the system (work of walls, of prescribed
// velocities and of body forces) against where it is (kinetic, stored in
// springs and bonds) or went (dissipated by damping, friction and bond
// softening). The balance closing is a physics test, not a formality.
#pragma once

#include <cmath>

#include "core/vec2.h"

namespace debond {

struct EnergyLedger {
  // State functions at the current time (unit: J).
  Real kinetic = 0;  ///< translational + rotational, at the step's mid-velocity
  Real strain = 0;   ///< springs of contacts, wall contacts and bonds (refreshed on demand)
  // Cumulative since the start (unit: J).
  Real wallWork = 0;    ///< done by the walls on the particles
  Real fixityWork = 0;  ///< done by prescribed velocity components
  Real bodyWork = 0;    ///< done by gravity and applied forces / moments
  Real damping = 0;     ///< dissipated by local and viscous damping (>= 0)
  Real friction = 0;    ///< dissipated by Coulomb slip (>= 0)
  Real softening = 0;   ///< dissipated by bonds: plastic work of softening bonds and the
                        ///< elastic energy released when brittle bonds break (>= 0)
  Real initial = 0;     ///< kinetic + strain when the ledger was started
  /// Spring energy of contacts that appeared already overlapping (a bond
  /// broken under compression falls back to a compressed contact): a source
  /// the fall-back model itself creates, booked so that the balance shows it.
  Real contactFormation = 0;

  Real input() const { return wallWork + fixityWork + bodyWork + contactFormation; }
  Real dissipated() const { return damping + friction + softening; }
  /// input + initial - (kinetic + strain + dissipated): zero for a closed balance.
  Real imbalance() const { return input() + initial - (kinetic + strain + dissipated()); }
};

}  // namespace debond
