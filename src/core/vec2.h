// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The scalar type and the 2D vector. This header, the contact frame
// (laws/contact_frame.h), the packing and the pictures are the only places
// that know the dimension: a 3D engine swaps Vec2 for Vec3 and the scalar
// spin for a vector spin here.
#pragma once

#include <cmath>

namespace debond {

/// All physics runs in double: micrometre particles in millimetre specimens,
/// and an energy ledger that must close to 1 %.
using Real = double;

inline constexpr Real kPi = 3.14159265358979323846;

/// Spin (angular velocity, moment) is a scalar about the out-of-plane axis in 2D.
using Spin = Real;

struct Vec2 {
  Real x = 0;
  Real y = 0;

  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(Real s) {
    x *= s;
    y *= s;
    return *this;
  }
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
  friend constexpr Vec2 operator*(Real s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, Real s) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

constexpr Real dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z component of a x b.
constexpr Real cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
/// w x r for a spin w about z.
constexpr Vec2 cross(Spin w, Vec2 r) { return {-w * r.y, w * r.x}; }
/// The tangent of docs/models.md section 1: s = (-n_y, n_x).
constexpr Vec2 perp(Vec2 n) { return {-n.y, n.x}; }
constexpr Real lengthSq(Vec2 a) { return dot(a, a); }
inline Real length(Vec2 a) { return std::sqrt(dot(a, a)); }

}  // namespace debond
