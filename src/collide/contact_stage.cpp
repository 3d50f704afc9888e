// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "collide/contact_stage.h"

#include "core/parallel.h"

namespace debond {

void rebuildContacts(ContactStore& contacts, CellGrid& grid, const ParticleStore& P,
                     const ExclusionList& exclude, const ContactLawTable& lawFor, Real thickness,
                     Real skin, Real& contactFormation) {
  std::vector<IndexPair> fresh;
  fresh.reserve(contacts.size() + 16);
  grid.findPairs(P.pos, P.radius, skin, exclude, fresh);

  ContactStore next;
  next.pair = std::move(fresh);
  const std::size_t nc = next.pair.size();
  next.shear.assign(nc, 0);
  next.kn.resize(nc);
  next.ks.resize(nc);
  next.mu.resize(nc);
  const ContactStore& old = contacts;
  std::size_t o = 0;
  auto key = [](IndexPair p) { return (std::uint64_t(p.i) << 32) | p.j; };
  for (std::size_t c = 0; c < nc; ++c) {
    const auto k = key(next.pair[c]);
    while (o < old.size() && key(old.pair[o]) < k) ++o;
    const bool carried = o < old.size() && key(old.pair[o]) == k;
    if (carried) next.shear[c] = old.shear[o];
    const auto [i, j] = next.pair[c];
    const LinearContactParams& law = lawFor(P.group[i], P.group[j]);
    next.kn[c] = contactNormalStiffness(law, P.radius[i], P.radius[j], thickness);
    next.ks[c] = next.kn[c] / law.stiffnessRatio;
    next.mu[c] = law.friction;
    // A contact that appears already overlapping (the pair of a bond that
    // just broke under compression) starts with spring energy nobody put in.
    if (!carried) {
      const Real overlap = P.radius[i] + P.radius[j] - length(P.pos[j] - P.pos[i]);
      if (overlap > 0) contactFormation += 0.5 * next.kn[c] * overlap * overlap;
    }
  }
  contacts = std::move(next);
}

Real evaluateContacts(ContactStore& C, const ForceTarget& target, Real dt,
                      std::vector<Real>& scratch) {
  const std::size_t blocks = blockCount(C.size(), kStageBlock);
  scratch.assign(std::max<std::size_t>(blocks, 1), 0);
  Real* partial = scratch.data();
  parallelForBlocks(C.size(), kStageBlock,
                    [&](std::size_t begin, std::size_t end, std::size_t blk) {
                      const ForceTarget t = target;
                      const IndexPair* pair = C.pair.data();
                      Real* shear = C.shear.data();
                      const Real *kn = C.kn.data(), *ks = C.ks.data(), *mu = C.mu.data();
                      Real friction = 0;
                      for (std::size_t c = begin; c < end; ++c) {
                        const auto [i, j] = pair[c];
                        // Most candidates in a bonded solid or a loose packing do not overlap:
                        // skip the frame (a sqrt and a division) for them.
                        const Real reach = t.radius[i] + t.radius[j];
                        if (lengthSq(t.pos[j] - t.pos[i]) >= reach * reach) {
                          shear[c] = 0;
                          t.clear(c);
                          continue;
                        }
                        const ContactFrame f = t.frame(i, j, dt);
                        const LinearSlipResult r = linearSlip(kn[c], ks[c], mu[c], f, shear[c]);
                        friction += r.frictionWork;
                        t.deliver(c, i, j, f, r.force);
                      }
                      partial[blk] = friction;
                    });
  return sumBlocks(scratch, blocks);
}

}  // namespace debond
