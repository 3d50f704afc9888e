// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "world/invariants.h"

#include <cmath>

#include "core/assert.h"

namespace debond {

#if defined(DEBOND_ASSERTS)
void checkInvariants(const World& w) {
  const ParticleStore& P = w.particles;
  const std::size_t n = P.size();
  DEBOND_ASSERT(P.tag.size() == n && P.tagToIndex.size() == n, "one tag per particle");
  for (std::size_t k = 0; k < n; ++k) {
    DEBOND_ASSERT(P.tag[k] < n, "particle tag in range");
    DEBOND_ASSERT(P.tagToIndex[P.tag[k]] == k, "tagToIndex is the inverse of tag");
    DEBOND_ASSERT(P.group[k] >= 0 && P.group[k] < w.groupCount(), "particle group in range");
  }
  DEBOND_ASSERT(w.contactLaw.size() == static_cast<std::size_t>(w.groupCount()) *
                                           static_cast<std::size_t>(w.groupCount()),
                "one contact law per group pair");

  const ContactStore& C = w.contacts;
  DEBOND_ASSERT(C.shear.size() == C.size() && C.kn.size() == C.size() && C.ks.size() == C.size() &&
                    C.mu.size() == C.size(),
                "contact arrays of one length");
  for (std::size_t c = 0; c < C.size(); ++c) {
    DEBOND_ASSERT(C.pair[c].i < C.pair[c].j && C.pair[c].j < n, "contact pair i < j < n");
    if (c > 0)
      DEBOND_ASSERT(C.pair[c - 1].i < C.pair[c].i ||
                        (C.pair[c - 1].i == C.pair[c].i && C.pair[c - 1].j < C.pair[c].j),
                    "contacts sorted by (i, j), no duplicate");
  }

  forEachStore(w.bonds, [&](const auto& B) {
    DEBOND_ASSERT(B.tagI.size() == B.size() && B.tagJ.size() == B.size() &&
                      B.j.size() == B.size() && B.coeffs.size() == B.size() &&
                      B.state.size() == B.size() && B.kind.size() == B.size(),
                  "bond arrays of one length");
    for (std::size_t b = 0; b < B.size(); ++b) {
      DEBOND_ASSERT(B.tagI[b] < n && B.tagJ[b] < n, "bond endpoint tags in range");
      DEBOND_ASSERT(B.i[b] == P.tagToIndex[B.tagI[b]] && B.j[b] == P.tagToIndex[B.tagJ[b]],
                    "bond indices follow their tags");
      DEBOND_ASSERT(B.kind[b] < w.bondKindNames.size(), "bond kind label in range");
    }
  });

  const WallContactStore& WC = w.wallContacts;
  for (std::size_t c = 0; c < WC.size(); ++c) {
    DEBOND_ASSERT(WC.segment[c] < w.segments.size(), "wall contact segment in range");
    DEBOND_ASSERT(WC.particle[c] < n, "wall contact particle in range");
  }
  for (const SegmentRef& s : w.segments)
    DEBOND_ASSERT(s.wall < w.walls.size(), "segment's wall in range");
  DEBOND_ASSERT(std::isfinite(w.dt) && w.dt > 0, "time step finite and positive");
}
#endif

}  // namespace debond
