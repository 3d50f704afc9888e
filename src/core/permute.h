// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Reordering of parallel arrays by one permutation (the particle, bond and
// contact stores re-sorted for cache locality).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace debond {

/// Reorder `a` so that new index k holds old index perm[k].
template <class T>
void applyPermutation(std::vector<T>& a, std::span<const std::uint32_t> perm) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < perm.size(); ++k) out[k] = a[perm[k]];
  a.swap(out);
}

/// The same permutation applied to several parallel arrays.
template <class... T>
void applyPermutation(std::span<const std::uint32_t> perm, std::vector<T>&... arrays) {
  (applyPermutation(arrays, perm), ...);
}

}  // namespace debond
