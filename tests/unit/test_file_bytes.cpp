// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// No byte of memory that was never written reaches a world file: the same
// world, built twice over heap and stack memory painted with two different
// byte patterns beforehand (a painting operator new, this test executable
// only), gives the same file byte for byte. A padding byte copied from an
// object into the file would carry the paint and differ.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#include "scenes/scenes.h"
#include "world/world.h"
#include "world/world_file.h"

namespace {
std::atomic<int> g_paint{-1};  // byte every fresh allocation is filled with; -1 = none

void* paintedAllocation(std::size_t n, std::size_t align) {
  n = n ? n : 1;
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (n + align - 1) / align * align)
                : std::malloc(n);
  if (!p) throw std::bad_alloc();
  if (const int b = g_paint.load(); b >= 0) std::memset(p, b, n);
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return paintedAllocation(n, 0); }
void* operator new[](std::size_t n) { return paintedAllocation(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return paintedAllocation(n, std::size_t(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return paintedAllocation(n, std::size_t(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace debond {
namespace {

/// Fill a stretch of the stack below the caller with `b`, so that the
/// temporaries of the next calls start from it.
[[gnu::noinline]] void paintStack(int b) {
  volatile unsigned char area[1 << 16];
  for (std::size_t k = 0; k < sizeof area; ++k) area[k] = static_cast<unsigned char>(b);
}

[[gnu::noinline]] std::string buildAndSave(int paint) {
  g_paint = paint;
  paintStack(paint);
  World w = scenes::bondedStrip(400, 1e-6, 1.5e-6, 2540, 0.5, 1);
  EXPECT_TRUE(initialize(w).empty());
  run(w, 50);
  World g = scenes::granularBox(200, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 3);
  EXPECT_TRUE(initialize(g).empty());
  run(g, 50);
  std::string bytes = encodeWorld(w, "extra") + encodeWorld(g);
  g_paint = -1;
  return bytes;
}

TEST(WorldFileBytes, IdenticalWorldsGiveIdenticalFilesWhateverTheMemoryHeld) {
  const std::string zero = buildAndSave(0x00);
  const std::string ones = buildAndSave(0xff);
  const std::string other = buildAndSave(0x5a);
  ASSERT_EQ(zero.size(), ones.size());
  std::size_t firstDiff = zero.size();
  for (std::size_t k = 0; k < zero.size(); ++k)
    if (zero[k] != ones[k] || zero[k] != other[k]) {
      firstDiff = k;
      break;
    }
  EXPECT_EQ(firstDiff, zero.size())
      << "the files differ from byte " << firstDiff << " of " << zero.size();
}

}  // namespace
}  // namespace debond
