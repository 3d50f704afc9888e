// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// One small parallel loop over fixed-size blocks. The partition into blocks
// depends only on the range and the block size, never on the thread count,
// so that per-block partial sums reduced in block order give bitwise the same
// result on 1 or N threads (the determinism test relies on this).
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace debond {

/// Number of blocks of `blockSize` covering [0, n).
constexpr std::size_t blockCount(std::size_t n, std::size_t blockSize) {
  return (n + blockSize - 1) / blockSize;
}

/// Calls fn(begin, end, block) for each block of [0, n), in parallel when
/// more than one block and more than one thread. fn must write only its own
/// block's data.
template <class Fn>
void parallelForBlocks(std::size_t n, std::size_t blockSize, Fn&& fn) {
  const auto blocks = static_cast<long>(blockCount(n, blockSize));
  if (blocks <= 1 || omp_get_max_threads() == 1) {
    for (long b = 0; b < blocks; ++b) {
      const std::size_t begin = static_cast<std::size_t>(b) * blockSize;
      fn(begin, std::min(n, begin + blockSize), static_cast<std::size_t>(b));
    }
    return;
  }
#pragma omp parallel for schedule(static)
  for (long b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * blockSize;
    fn(begin, std::min(n, begin + blockSize), static_cast<std::size_t>(b));
  }
}

}  // namespace debond
