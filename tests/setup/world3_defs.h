// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Small 3D scenarios made in code (world.dimension = 3), for the set-up and
// run tests of the sphere world.
#pragma once

#include "scenario/scenario_def.h"

namespace debond::test {

inline SourcePos posAt(int line, const std::string& key) {
  SourcePos p;
  p.file = "bar.toml";
  p.line = line;
  p.column = 1;
  p.key = key;
  return p;
}

inline Region3Def box3(Vec3 lo, Vec3 hi) {
  Region3Def r;
  r.shape = Region3Def::Shape::Box;
  r.min = lo;
  r.max = hi;
  return r;
}

/// A simple cubic lattice of spheres of radius R, nx x ny x nz of them
/// (centres at R, 3R, ... along each axis), in one group "bar" of contact
/// modulus `ec`.
inline ScenarioDef cubicBar(Real R, int nx, int ny, int nz, Real ec = 1e9) {
  ScenarioDef def;
  def.name = "bar3";
  def.file = "bar.toml";
  def.dimension = 3;
  def.localDamping = 0.7;
  MaterialDef m;
  m.name = "solid";
  m.density = 2500;
  m.contactModulus = ec;
  m.friction = 0.5;
  def.materials.push_back(m);
  GroupDef g;
  g.name = "bar";
  g.material = "solid";
  g.at = posAt(5, "group[0]");
  g.regionAt = g.at;
  def.groups.push_back(g);
  def.specimen.kind = SpecimenDef::Kind::SimpleCubic;
  def.specimen.radius = R;
  // Half a radius of room beyond the last sphere on each side.
  def.specimen.region3 =
      box3({0, 0, 0}, {(2 * nx + 0.5) * R, (2 * ny + 0.5) * R, (2 * nz + 0.5) * R});
  def.specimen.at = posAt(9, "specimen");
  def.specimen.regionAt = posAt(10, "specimen.region");
  def.bondGapTolerance = 0.1 * R;
  return def;
}

inline BondDef parallelRule(const std::string& a, const std::string& b, const std::string& kind,
                            Real stiffness, Real strength) {
  BondDef r;
  r.groupA = a;
  r.groupB = b;
  r.kind = kind;
  r.model = "parallel_bond";
  ParallelBond::Params p;
  p.normalStiffness = stiffness;
  p.tensileStrength = strength;
  p.shearStrength = strength;
  r.params = p;
  r.at = posAt(20, "bonds.rule[0]");
  return r;
}

}  // namespace debond::test
