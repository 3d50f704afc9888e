// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The walls as flat segments, and the transient disc-wall contacts.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// Flattened wall segments: segment k joins vertex `first` and `first + 1` of `wall`.
struct SegmentRef {
  std::uint32_t wall;
  std::uint32_t first;
  bool hasPrev;
  bool hasNext;
};

/// Candidate disc-wall contacts, sorted by (segment, particle).
struct WallContactStore {
  std::vector<std::uint32_t> segment;
  std::vector<std::uint32_t> particle;
  std::vector<Real> shear;
  std::vector<Real> kn, ks, mu;
  std::size_t size() const { return particle.size(); }
};

}  // namespace debond
