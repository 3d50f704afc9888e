// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Small scene builders shared by tests and benchmarks (Box2D's
// shared/benchmarks idea): each returns a World ready for initialize().
#pragma once

#include <cstdint>

#include "world/world.h"

namespace debond::scenes {

/// Deterministic uniform numbers in [0, 1) (splitmix64), independent of the
/// standard library so scenes are the same on every platform.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  Real uniform() { return Real(next() >> 11) * (1.0 / 9007199254740992.0); }
};

/// A box of four walls (polyline segments) around [0, W] x [0, H].
void addBoxWalls(World& w, Real width, Real height, const LinearContactParams& law);

/// Granular B2-style scene: n unbonded discs, radii uniform in [rMin, rMax],
/// on a jittered square lattice inside a box of four walls that move inwards
/// at `wallSpeed` (unit: m/s). Density in kg/m^3, friction mu.
World granularBox(std::size_t n, Real rMin, Real rMax, Real density, Real modulus, Real mu,
                  Real wallSpeed, std::uint64_t seed);

}  // namespace debond::scenes

namespace debond::scenes {

/// Hexagonal lattice of about n equal discs (radius (rMin + rMax)/2) in a
/// strip ten times longer than wide, every touching pair parallel-bonded
/// (glass-like: 60 GPa bond modulus), the three left and right columns pulled
/// apart at +-`pullSpeed` (unit: m/s). The B1 benchmark scene.
World bondedStrip(std::size_t n, Real rMin, Real rMax, Real density, Real pullSpeed,
                  std::uint64_t seed);

}  // namespace debond::scenes
