// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D vector, and the exact rotation the 3D contact frame uses to carry
// stored vectors to a new contact plane (docs/models.md, "3D").
#pragma once

#include <cmath>

#include "core/vec2.h"

namespace debond {

struct Vec3 {
  Real x = 0;
  Real y = 0;
  Real z = 0;

  constexpr Vec3& operator+=(Vec3 o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3& operator-=(Vec3 o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3& operator*=(Real s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr Vec3 operator*(Real s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr Vec3 operator*(Vec3 a, Real s) { return {s * a.x, s * a.y, s * a.z}; }
  friend constexpr bool operator==(Vec3 a, Vec3 b) = default;
};

constexpr Real dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr Real lengthSq(Vec3 a) { return dot(a, a); }
inline Real length(Vec3 a) { return std::sqrt(dot(a, a)); }

/// Rotation of v about the unit axis u by the angle whose cosine and sine
/// are c and s (Rodrigues): v c + (u x v) s + u (u . v)(1 - c). Exact for
/// any angle, unlike its linearised form v + theta u x v.
constexpr Vec3 rotateAbout(Vec3 v, Vec3 u, Real c, Real s) {
  return c * v + s * cross(u, v) + ((1 - c) * dot(u, v)) * u;
}

}  // namespace debond
