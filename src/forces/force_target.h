// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Where the force stages put an interaction's force: on one thread straight
// onto the two particles, on several into the interaction's own record,
// which the particles gather in record order (the same sums either way).
// Every force stage works on fixed blocks of kStageBlock interactions and
// writes only its own records and its own block's partial sums, reduced in
// block order: bitwise the same result for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "laws/contact_frame.h"
#include "particles/force_record.h"
#include "particles/particle_store.h"

namespace debond {

/// Interactions (or particles) per block of a parallel stage.
inline constexpr std::size_t kStageBlock = 2048;

/// Sum of per-block partials in block order.
inline Real sumBlocks(const std::vector<Real>& partial, std::size_t blocks) {
  Real s = 0;
  for (std::size_t b = 0; b < blocks; ++b) s += partial[b];
  return s;
}

/// The particle arrays a force stage reads and writes, as raw pointers copied
/// into each block's locals: the hot loops then keep them in registers
/// instead of reloading them through the stores after every write.
struct ForceTarget {
  const Vec2* pos;
  const Vec2* vel;
  const Spin* spin;
  const Real* radius;
  Vec2* force;
  Spin* moment;
  ForceRecord* records;
  bool scatter;

  ForceTarget(ParticleStore& p, ForceRecord* recordsOut, bool scatterToParticles)
      : pos(p.pos.data()),
        vel(p.vel.data()),
        spin(p.spin.data()),
        radius(p.radius.data()),
        force(p.force.data()),
        moment(p.moment.data()),
        records(recordsOut),
        scatter(scatterToParticles) {}

  ContactFrame frame(std::uint32_t i, std::uint32_t j, Real dt) const {
    return makeFrame(pos[i], pos[j], radius[i], radius[j], vel[i], vel[j], spin[i], spin[j], dt);
  }

  /// Deliver one interaction's force: on one thread straight onto the two
  /// particles, otherwise into its record for the ordered gather. Both add
  /// the contributions to each particle in record order: the same bits.
  void deliver(std::size_t r, std::uint32_t i, std::uint32_t j, const ContactFrame& f,
               const FrameForce& q) const {
    const ForceRecord rec{forceOnJ(f, q), momentOnI(f, q), momentOnJ(f, q)};
    if (!scatter) {
      records[r] = rec;
      return;
    }
    force[i] -= rec.fj;
    moment[i] += rec.mi;
    force[j] += rec.fj;
    moment[j] += rec.mj;
  }
  void clear(std::size_t r) const {
    if (!scatter) records[r] = {};
  }
};

}  // namespace debond
