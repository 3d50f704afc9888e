// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bond stage of a step: one homogeneous loop per bond model (one inline
// law, no dispatch per bond), in parallel over fixed blocks of bonds.
#pragma once

#include <algorithm>
#include <vector>

#include "core/parallel.h"
#include "forces/force_target.h"
#include "laws/bond_common.h"
#include "laws/contact_frame.h"

namespace debond {

struct BondStageTotals {
  Real dissipated = 0;
  bool events = false;
};

/// One bond model's loop of a step into `target`, whose records for this
/// store start at `offset`.
template <class Store>
BondStageTotals evaluateBonds(Store& B, const ForceTarget& target, std::size_t offset, Real dt,
                              std::vector<Real>& partial) {
  using M = typename Store::Model;
  const std::size_t blocks = blockCount(B.size(), kStageBlock);
  partial.assign(2 * std::max<std::size_t>(blocks, 1), 0);
  Real* partialOut = partial.data();
  parallelForBlocks(
      B.size(), kStageBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
        const ForceTarget t = target;
        const std::uint32_t* bi = B.i.data();
        const std::uint32_t* bj = B.j.data();
        const typename M::Coeffs* coeffs = B.coeffs.data();
        BondState* state = B.state.data();
        Real dissipated = 0, events = 0;
        // In runs of bonds: the frames first, in one vectorised loop over the
        // run (gathers, independent square roots and divisions), then the laws.
        FrameBatch<64> frames;
        for (std::size_t run = begin; run < end; run += frames.kSize) {
          const std::size_t count = std::min(end - run, frames.kSize);
          makeFrames(frames, count, bi + run, bj + run, t.pos, t.radius, t.vel, t.spin, dt);
          for (std::size_t k = 0; k < count; ++k) {
            const std::size_t b = run + k;
            BondState& s = state[b];
            if (s.status == BondStatus::Broken) {
              t.clear(offset + b);
              continue;
            }
            const ContactFrame f = frames.frame(k);
            const BondStepResult r = M::step(coeffs[b], f, s);
            dissipated += r.dissipated;
            if (r.broke || r.yielded) events += 1;
            t.deliver(offset + b, bi[b], bj[b], f, r.force);
          }
        }
        partialOut[2 * blk] = dissipated;
        partialOut[2 * blk + 1] = events;
      });
  BondStageTotals t;
  for (std::size_t blk = 0; blk < blocks; ++blk) {
    t.dissipated += partial[2 * blk];
    t.events = t.events || partial[2 * blk + 1] > 0;
  }
  return t;
}

}  // namespace debond
