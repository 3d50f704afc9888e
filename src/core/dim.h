// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The dimension policy: what a stage needs to know about the dimension,
// gathered in one type so that the 2D and the 3D engine are two
// instantiations of the same templates (DESIGN.md, "One engine, two
// dimensions"). Dim2 is the disc world of unit thickness t (scalar spin about
// z); Dim3 is the sphere world (vector spin).
#pragma once

#include <cstdint>

#include "core/vec2.h"
#include "core/vec3.h"

namespace debond {

struct Dim2 {
  static constexpr int kDim = 2;
  /// Components of the spin (angular velocity, moment).
  static constexpr int kSpinDim = 1;
  using Vec = Vec2;
  using Spin = Real;
  /// Disc of radius r and thickness t: m = rho pi r^2 t.
  static constexpr Real mass(Real density, Real r, Real thickness) {
    return density * kPi * r * r * thickness;
  }
  /// I = m r^2 / 2.
  static constexpr Real inertia(Real m, Real r) { return 0.5 * m * r * r; }
  static constexpr Real* components(Vec* v) { return &v->x; }
  static constexpr const Real* components(const Vec* v) { return &v->x; }
  static constexpr Real* spinComponents(Spin* w) { return w; }
  static constexpr const Real* spinComponents(const Spin* w) { return w; }
};

struct Dim3 {
  static constexpr int kDim = 3;
  static constexpr int kSpinDim = 3;
  using Vec = Vec3;
  using Spin = Vec3;
  /// Sphere of radius r: m = rho (4/3) pi r^3 (no thickness in 3D).
  static constexpr Real mass(Real density, Real r, Real /*thickness*/) {
    return density * (4.0 / 3.0) * kPi * r * r * r;
  }
  /// I = (2/5) m r^2: a sphere's inertia is isotropic.
  static constexpr Real inertia(Real m, Real r) { return 0.4 * m * r * r; }
  static constexpr Real* components(Vec* v) { return &v->x; }
  static constexpr const Real* components(const Vec* v) { return &v->x; }
  static constexpr Real* spinComponents(Spin* w) { return &w->x; }
  static constexpr const Real* spinComponents(const Spin* w) { return &w->x; }
};

}  // namespace debond
