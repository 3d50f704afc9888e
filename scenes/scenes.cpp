// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Scene builders for tests and benchmarks.
#include "scenes/scenes.h"

#include <cmath>

#include "world/install.h"

namespace debond::scenes {

void addBoxWalls(World& w, Real width, Real height, const LinearContactParams& law) {
  // Each wall is one segment whose normal side faces the box interior; the
  // contact law is symmetric, so orientation only matters for the name.
  const Vec2 c00{0, 0}, c10{width, 0}, c11{width, height}, c01{0, height};
  auto add = [&](const char* name, Vec2 a, Vec2 b) {
    Wall wall;
    wall.name = name;
    wall.points = {a, b};
    wall.contact = law;
    wall.reference = 0.5 * (a + b);
    w.walls.push_back(wall);
  };
  add("bottom", c00, c10);
  add("right", c10, c11);
  add("top", c11, c01);
  add("left", c01, c00);
}

World granularBox(std::size_t n, Real rMin, Real rMax, Real density, Real modulus, Real mu,
                  Real wallSpeed, std::uint64_t seed) {
  World w;
  w.group("grain");
  LinearContactParams law;
  law.modulus = modulus;
  law.stiffnessRatio = 1;
  law.friction = mu;
  w.setContactLawAll(law);
  SplitMix rng{seed};
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(Real(n))));
  const Real pitch = 2 * rMax * 1.05;
  for (std::size_t k = 0; k < n; ++k) {
    const Real r = rMin + (rMax - rMin) * rng.uniform();
    const Real jx = (rng.uniform() - 0.5) * 0.04 * rMax;
    const Real jy = (rng.uniform() - 0.5) * 0.04 * rMax;
    const Vec2 x{pitch * (Real(k % side) + 0.5) + jx, pitch * (Real(k / side) + 0.5) + jy};
    w.particles.add(x, r, density, w.settings.thickness, 0);
  }
  const Real size = pitch * Real(side);
  LinearContactParams wallLaw;
  wallLaw.normalStiffness = modulus * w.settings.thickness;
  wallLaw.stiffnessRatio = 1;
  wallLaw.friction = mu;
  addBoxWalls(w, size, size, wallLaw);
  w.walls[0].velocity = {0, wallSpeed};
  w.walls[1].velocity = {-wallSpeed, 0};
  w.walls[2].velocity = {0, -wallSpeed};
  w.walls[3].velocity = {wallSpeed, 0};
  w.settings.localDamping = 0.3;
  return w;
}

}  // namespace debond::scenes

namespace debond::scenes {

World bondedStrip(std::size_t n, Real rMin, Real rMax, Real density, Real pullSpeed,
                  std::uint64_t seed) {
  (void)seed;
  World w;
  w.group("fibre");
  const Real r = 0.5 * (rMin + rMax);
  LinearContactParams law;
  law.modulus = 60e9;
  law.stiffnessRatio = 2.5;
  law.friction = 0.5;
  w.setContactLawAll(law);
  // rows x cols ~ n with cols ~ 10 * rows * (height per row / width per col).
  const Real dy = std::sqrt(3.0) * r;
  const auto rows = std::max<std::size_t>(2, std::size_t(std::sqrt(Real(n) * 2 * r / (10 * dy))));
  const std::size_t cols = (n + rows - 1) / rows;
  for (std::size_t row = 0; row < rows; ++row)
    for (std::size_t col = 0; col < cols && w.particles.size() < n; ++col) {
      const Real x = 2 * r * Real(col) + (row % 2 ? r : 0);
      w.particles.add({x, dy * Real(row)}, r, density, w.settings.thickness, 0);
    }
  ParallelBond::Params pb;
  pb.modulus = 60e9;
  pb.stiffnessRatio = 2.5;
  pb.tensileStrength = 1e12;  // unbreakable: the benchmark measures steady cost
  pb.shearStrength = 1e12;
  const BondRule rule{BondRule::kAnyGroup, BondRule::kAnyGroup, "fibre", pb};
  installBonds(w, std::span(&rule, 1), 1e-3 * r);
  const Real xMax = 2 * r * Real(cols);
  for (std::size_t p = 0; p < w.particles.size(); ++p) {
    const Real x = w.particles.pos[p].x;
    if (x < 6 * r || x > xMax - 6 * r) {
      w.particles.fixity[p] = kFixVx | kFixVy;
      w.particles.fixedVel[p] = {x < 6 * r ? -pullSpeed : pullSpeed, 0};
      w.particles.vel[p] = w.particles.fixedVel[p];
    }
  }
  w.settings.localDamping = 0.0;
  return w;
}

}  // namespace debond::scenes
