// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// buildWorld3 on 3D scenarios made in code: lattice counts and bonds from
// the lattice's geometry, groups by region, boundary fixity, the walls'
// default stiffness from the contact law's closed form, and errors that
// name the file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenario/parse.h"
#include "setup/build_world3.h"
#include "setup/microbond3.h"
#include "world3_defs.h"

namespace debond {
namespace {

using test::box3;
using test::cubicBar;
using test::parallelRule;
using test::posAt;

constexpr Real R = 1e-6;

bool hasError(const BuildResult3& b, const std::string& text) {
  for (const auto& e : b.errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

std::string allErrors(const BuildResult3& b) {
  std::string s;
  for (const auto& e : b.errors) s += e + "\n";
  return s;
}

std::size_t bondsOfKind(const World3& w, const std::string& kind) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == kind) return w.bondCounts.byKind[k][0];
  return 0;
}

TEST(BuildWorld3, SimpleCubicLatticeCountsAndTouchingBonds) {
  ScenarioDef def = cubicBar(R, 5, 4, 3);
  def.bonds.push_back(parallelRule("bar", "bar", "bar", 1e15, 1e7));
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  EXPECT_EQ(b.world.particles.size(), 5u * 4 * 3);
  // Touching neighbours on a cubic grid: (nx - 1) ny nz + nx (ny - 1) nz + nx ny (nz - 1);
  // the diagonal ones are 2 (sqrt 2 - 1) R apart, far beyond the tolerance.
  EXPECT_EQ(bondsOfKind(b.world, "bar"), 4u * 4 * 3 + 5 * 3 * 3 + 5 * 4 * 2);
  // Solid fraction of the lattice: 60 spheres over the box.
  const Real box = 10.5 * 8.5 * 6.5 * R * R * R;
  EXPECT_NEAR(b.packing.stats.porosity, 1 - 60 * 4 * kPi / 3 * R * R * R / box, 1e-9);
  EXPECT_NEAR(b.packing.bondCoordination, 2.0 * 133 / 60, 1e-12);
  ASSERT_EQ(b.groups.size(), 1u);
  EXPECT_EQ(b.groups[0].particles, 60u);
  EXPECT_FALSE(b.specimen.empty());
  // Mass of a sphere: rho 4/3 pi R^3.
  EXPECT_NEAR(b.world.particles.mass[0], 2500 * 4 * kPi / 3 * R * R * R, 1e-27);
}

TEST(BuildWorld3, ABondRulesRegionTakesThePairsWhoseContactPointLiesInside) {
  // 5 x 4 x 3 spheres, centres at R, 3R, ... The first rule takes the pairs
  // whose contact point has x < 4.5R: the x-contacts at 2R and 4R (2 x 4 x 3)
  // and the y- and z-contacts of the two columns at x = R, 3R (2 x 3 x 3 and
  // 2 x 4 x 2); the second rule the other 133 - 58.
  ScenarioDef def = cubicBar(R, 5, 4, 3);
  BondDef left = parallelRule("bar", "bar", "left", 1e15, 1e7);
  left.region3 = box3({-R, -R, -R}, {4.5 * R, 9 * R, 7 * R});
  def.bonds.push_back(left);
  def.bonds.push_back(parallelRule("bar", "bar", "rest", 1e15, 1e7));
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  std::printf("[ bond region ] left %zu, rest %zu\n", bondsOfKind(b.world, "left"),
              bondsOfKind(b.world, "rest"));
  EXPECT_EQ(bondsOfKind(b.world, "left"), 24u + 18 + 16);
  EXPECT_EQ(bondsOfKind(b.world, "rest"), 133u - 58);
}

TEST(BuildWorld3, FccInteriorSphereHasTwelveBonds) {
  ScenarioDef def = cubicBar(R, 1, 1, 1);
  def.specimen.kind = SpecimenDef::Kind::Fcc;
  const Real a = 2 * std::sqrt(Real(2)) * R;  // the cubic cell
  def.specimen.region3 = box3({0, 0, 0}, {3 * a + 2.1 * R, 3 * a + 2.1 * R, 3 * a + 2.1 * R});
  def.bonds.push_back(parallelRule("bar", "bar", "bar", 1e15, 1e7));
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  // The sphere nearest the centre is surrounded: 12 touching neighbours.
  const ParticleStore3& P = b.world.particles;
  const Vec3 mid{1.5 * a + R, 1.5 * a + R, 1.5 * a + R};
  std::uint32_t centre = 0;
  for (std::uint32_t p = 0; p < P.size(); ++p)
    if (length(P.pos[p] - mid) < length(P.pos[centre] - mid)) centre = p;
  int bonds = 0;
  forEachStore(b.world.bonds, [&](const auto& store) {
    for (std::size_t k = 0; k < store.size(); ++k)
      bonds += store.i[k] == centre || store.j[k] == centre;
  });
  EXPECT_EQ(bonds, 12);
}

TEST(BuildWorld3, GroupsByRegionFirstMatchAndBondRulesByGroupPair) {
  ScenarioDef def = cubicBar(R, 5, 5, 5);
  GroupDef top = def.groups[0];
  top.name = "top";
  top.region3 = box3({-1, -1, 6 * R}, {1, 1, 1});  // the layers at z = 7R and 9R
  top.regionAt = posAt(7, "group[0].region");
  def.groups[0].name = "bottom";
  def.groups.insert(def.groups.begin(), top);
  def.bonds.push_back(parallelRule("top", "top", "a", 1e15, 1e7));
  def.bonds.push_back(parallelRule("bottom", "bottom", "b", 1e15, 1e7));
  def.bonds.push_back(parallelRule("top", "bottom", "interface", 1e15, 1e7));
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  ASSERT_EQ(b.groups.size(), 2u);
  EXPECT_EQ(b.groups[0].name, "top");
  EXPECT_EQ(b.groups[0].particles, 50u);
  EXPECT_EQ(b.groups[1].particles, 75u);
  for (std::size_t p = 0; p < b.world.particles.size(); ++p)
    EXPECT_EQ(b.world.particles.group[p], b.world.particles.pos[p].z > 6 * R ? 0 : 1);
  // A layer of 5 x 5 has 2 x 5 x 4 bonds in it, and 25 to the next layer.
  EXPECT_EQ(bondsOfKind(b.world, "a"), 2u * 40 + 25);
  EXPECT_EQ(bondsOfKind(b.world, "b"), 3u * 40 + 2 * 25);
  EXPECT_EQ(bondsOfKind(b.world, "interface"), 25u);
  // The group's solid fraction: its spheres over its part of the box.
  const Real topVolume = 10.5 * 10.5 * 4.5 * R * R * R;
  EXPECT_NEAR(b.groups[0].solidFraction, 50 * 4 * kPi / 3 * R * R * R / topVolume, 1e-3);
}

TEST(BuildWorld3, BoundaryFixityVelocityAndLoadingSource) {
  ScenarioDef def = cubicBar(R, 3, 3, 4);
  BoundaryDef base;
  base.name = "base";
  base.select.region3 = box3({-1, -1, -1}, {1, 1, 2 * R});
  base.fixVx = base.fixVy = base.fixVz = true;
  base.at = posAt(30, "boundary[0].select");
  BoundaryDef top;
  top.name = "top";
  top.select.region3 = box3({-1, -1, 6 * R}, {1, 1, 1});
  top.fixVz = true;
  top.fixWx = top.fixWy = top.fixSpin = true;
  top.velocity3 = {0, 0, 0.01};
  top.spin3 = {0, 0, 0};
  top.at = posAt(35, "boundary[1].select");
  def.boundaries = {base, top};
  def.loading.source = "boundary:top";
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  const ParticleStore3& P = b.world.particles;
  int fixedBase = 0, driven = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (P.pos[p].z < 2 * R) {
      EXPECT_EQ(P.fixity[p], kFixVx | kFixVy | kFixVz);
      ++fixedBase;
    } else if (P.pos[p].z > 6 * R) {
      EXPECT_EQ(P.fixity[p], kFixVz | kFixWx | kFixWy | kFixWz);
      EXPECT_EQ(P.fixedVel[p].z, 0.01);
      EXPECT_EQ(P.vel[p].z, 0.01);
      ++driven;
    } else {
      EXPECT_EQ(P.fixity[p], 0);
    }
  }
  EXPECT_EQ(fixedBase, 9);
  EXPECT_EQ(driven, 9);
  EXPECT_EQ(b.loading.driven.size(), 9u);
  EXPECT_EQ(b.loading.held.size(), 9u);
  EXPECT_EQ(b.loading.speed, 0.01);
  EXPECT_EQ(b.loading.wall, -1);
}

TEST(BuildWorld3, WallStiffnessDefaultsToFactorTimesStiffestContact) {
  const Real ec = 2e9;
  ScenarioDef def = cubicBar(R, 3, 3, 3, ec);
  Wall3Def lid;
  lid.name = "lid";
  lid.kind = Wall3Def::Kind::Plane;
  lid.point = {0, 0, 6.5 * R};
  lid.normal = {0, 0, -1};
  lid.velocity = {0, 0, -0.02};
  lid.stiffnessFactor = 10;
  lid.at = posAt(40, "wall[0]");
  Wall3Def floor = lid;
  floor.name = "floor";
  floor.kind = Wall3Def::Kind::Rectangle;
  floor.point = {3 * R, 3 * R, 0};
  floor.normal = {0, 0, 1};
  floor.halfA = {4 * R, 0, 0};
  floor.halfB = {0, 4 * R, 0};
  floor.velocity = {};
  floor.stiffness = 123.0;
  def.walls3 = {lid, floor};
  def.loading.source = "wall:lid";
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  ASSERT_EQ(b.world.walls.size(), 2u);
  // Equal touching spheres: Kn = Ec pi R^2 / (2R) = pi Ec R / 2 (docs/models.md, 3D laws).
  EXPECT_NEAR(b.world.walls[0].contact.normalStiffness, 10 * kPi * ec * R / 2,
              1e-12 * 10 * kPi * ec * R / 2);
  EXPECT_EQ(b.world.walls[1].contact.normalStiffness, 123.0);
  EXPECT_EQ(b.world.walls[0].velocity.z, -0.02);
  EXPECT_EQ(b.loading.wall, 0);
  EXPECT_EQ(b.loading.speed, 0.02);
}

TEST(BuildWorld3, ErrorsNameFileLineAndKey) {
  {
    ScenarioDef def = cubicBar(R, 3, 3, 3);
    GroupDef empty = def.groups[0];
    empty.name = "nowhere";
    empty.region3 = box3({1, 1, 1}, {2, 2, 2});
    empty.regionAt = posAt(12, "group[1].region");
    def.groups.push_back(empty);
    const BuildResult3 b = buildWorld3(def);
    EXPECT_TRUE(hasError(b, "bar.toml:12:1: group[1].region: group 'nowhere' holds no particles"))
        << allErrors(b);
  }
  {
    ScenarioDef def = cubicBar(R, 3, 3, 3);
    def.groups[0].material = "steel";
    const BuildResult3 b = buildWorld3(def);
    EXPECT_TRUE(hasError(b, "bar.toml:5:1: group[0]: group 'bar' names unknown material 'steel'"))
        << allErrors(b);
  }
  {
    ScenarioDef def = cubicBar(R, 3, 3, 3);
    BoundaryDef bc;
    bc.name = "grip";
    bc.select.region3 = box3({1, 1, 1}, {2, 2, 2});
    bc.fixVx = true;
    bc.at = posAt(31, "boundary[0].select");
    def.boundaries.push_back(bc);
    const BuildResult3 b = buildWorld3(def);
    EXPECT_TRUE(
        hasError(b, "bar.toml:31:1: boundary[0].select: boundary 'grip' selects no particles"))
        << allErrors(b);
    def.boundaries[0].select.region3.reset();
    def.boundaries[0].velocityTable = {{0, {}}, {1, {1, 0}}};
    const BuildResult3 t = buildWorld3(def);
    EXPECT_TRUE(hasError(t, "bar.toml:31:1: boundary[0].select: boundary 'grip': velocity_table"))
        << allErrors(t);
  }
  {
    ScenarioDef def = cubicBar(R, 3, 3, 3);
    Wall3Def bad;
    bad.name = "bad";
    bad.kind = Wall3Def::Kind::Polygons;
    bad.facets = {{{0, 0, 0}, {1e-6, 0, 0}}};  // two vertices
    bad.at = posAt(44, "wall[0]");
    def.walls3.push_back(bad);
    const BuildResult3 b = buildWorld3(def);
    EXPECT_TRUE(hasError(b, "bar.toml:44:1: wall[0]: wall 'bad'")) << allErrors(b);
  }
  {
    ScenarioDef def = cubicBar(R, 3, 3, 3);
    def.bonds.push_back(parallelRule("bar", "glass", "x", 1e15, 1e7));
    const BuildResult3 b = buildWorld3(def);
    EXPECT_TRUE(hasError(b, "bar.toml:20:1: bonds.rule[0]: bond rule names unknown group 'glass'"))
        << allErrors(b);
  }
}

TEST(BuildWorld3, RandomPackingIsThePackersAndItsPorosityIsTheSpheres) {
  ScenarioDef def = cubicBar(R, 1, 1, 1);
  def.specimen.kind = SpecimenDef::Kind::Random;
  def.specimen.radiusMin = R;
  def.specimen.radiusMax = 1.3 * R;
  def.specimen.porosity = 0.42;
  def.specimen.seed = 3;
  def.specimen.region3 = box3({0, 0, 0}, {14 * R, 14 * R, 14 * R});
  const BuildResult3 b = buildWorld3(def);
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  // The packer's spheres, in its order.
  SpherePackParams pp;
  pp.sizes = SizeDistribution::uniform(R, 1.3 * R);
  pp.porosity = 0.42;
  pp.seed = 3;
  const SpherePack pack = packSpheres(Region3::box({0, 0, 0}, {14 * R, 14 * R, 14 * R}), pp);
  const ParticleStore3& P = b.world.particles;
  ASSERT_EQ(P.size(), pack.centre.size());
  EXPECT_GT(P.size(), 200u);
  Real solid = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    EXPECT_EQ(P.pos[p], pack.centre[p]);
    EXPECT_EQ(P.radius[p], pack.radius[p]);
    EXPECT_TRUE(P.radius[p] >= R && P.radius[p] <= 1.3 * R);
    solid += 4 * kPi / 3 * P.radius[p] * P.radius[p] * P.radius[p];
  }
  // Porosity: 1 - sphere volume / box volume.
  EXPECT_NEAR(b.packing.stats.porosity, 1 - solid / (14 * 14 * 14 * R * R * R), 1e-12);
  EXPECT_NEAR(b.groups[0].solidFraction, solid / (14 * 14 * 14 * R * R * R), 1e-12);
  // The same seed gives the same specimen, bit for bit.
  EXPECT_EQ(buildWorld3(def).specimen, b.specimen);
}

// The 3D microbond with the fibre's own sphere radii: the fibre cylinder is
// packed with them, the droplet around it with the specimen's, and the
// interface bonds bridge the seam between the two packings.
TEST(BuildWorld3, MicrobondFibrePackedOnItsOwnAndTheSeamBonded) {
  const std::string file = std::string(DEBOND_RUNS_TEST_DIR) + "/microbond3d-coarse.toml";
  auto build = [&](const std::vector<std::string>& overrides) {
    const ParseResult parsed = parseScenario(file, overrides);
    if (!parsed.scenario) {
      BuildResult3 failed;
      failed.errors.push_back(file + ": does not parse");
      return failed;
    }
    return buildWorld3(*parsed.scenario);
  };
  const BuildResult3 b = build({});
  ASSERT_TRUE(b.errors.empty()) << allErrors(b);
  const World3& w = b.world;
  const ParticleStore3& P = w.particles;
  const Real rf = 14.17e-6;
  std::size_t fibre = 0, matrix = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real rho = std::hypot(P.pos[p].y, P.pos[p].z);
    if (w.groupNames[std::size_t(P.group[p])] == "fibre") {
      ++fibre;
      EXPECT_TRUE(P.radius[p] >= 1.5e-6 && P.radius[p] <= 2e-6) << P.radius[p];
      EXPECT_LE(rho, rf);
    } else {
      ++matrix;
      EXPECT_TRUE(P.radius[p] >= 2.5e-6 && P.radius[p] <= 3.5e-6) << P.radius[p];
      // Outside the cylinder to the packer's crossing tolerance.
      EXPECT_GE(rho - P.radius[p], rf - 1e-8);
    }
    EXPECT_GE(P.pos[p].y, 0);
    EXPECT_GE(P.pos[p].z, 0);
  }
  // Roller symmetry planes: a sphere that touches y = 0 (to the packer's
  // tolerance: its centre within 1.05 radii) has vy and the spins
  // about x and z fixed at zero, one that touches z = 0 vz and the spins
  // about x and y; the others only what the held end fixes (vx, vy, vz).
  std::size_t onY = 0, onZ = 0;
  const std::uint8_t heldBits = kFixVx | kFixVy | kFixVz;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const bool y = P.pos[p].y < 1.05 * P.radius[p], z = P.pos[p].z < 1.05 * P.radius[p];
    const bool held = (P.fixity[p] & kFixVx) != 0;
    std::uint8_t want = (held ? heldBits : 0) | (y ? kFixVy | kFixWx | kFixWz : 0) |
                        (z ? kFixVz | kFixWx | kFixWy : 0);
    EXPECT_EQ(P.fixity[p], want) << p;
    if (y) {
      EXPECT_EQ(P.fixedVel[p].y, 0);
    }
    if (z) {
      EXPECT_EQ(P.fixedSpin[p].x, 0);
    }
    onY += y, onZ += z;
  }
  EXPECT_GT(onY, 20u);
  EXPECT_GT(onZ, 20u);
  // About seven fibre spheres across the diameter: far more fibre than matrix spheres.
  EXPECT_GT(fibre, 2 * matrix);
  EXPECT_GT(matrix, 50u);
  // Without the interface's own gap the seam leaves few interface bonds.
  const BuildResult3 narrow = build({"microbond.interface_gap_tolerance=0"});
  ASSERT_TRUE(narrow.errors.empty()) << allErrors(narrow);
  EXPECT_GT(bondsOfKind(w, "interface"), 3 * bondsOfKind(narrow.world, "interface"));
  // With frictionless contact planes only the held end is fixed.
  const BuildResult3 contact = build({"microbond.symmetry_plane=\"contact\""});
  ASSERT_TRUE(contact.errors.empty()) << allErrors(contact);
  for (std::size_t p = 0; p < contact.world.particles.size(); ++p) {
    const std::uint8_t f = contact.world.particles.fixity[p];
    EXPECT_TRUE(f == 0 || f == heldBits) << p << " " << int(f);
  }
  // The matrix and fibre bonds are the same: only fibre-matrix pairs take the wider gap.
  EXPECT_EQ(bondsOfKind(w, "matrix"), bondsOfKind(narrow.world, "matrix"));
  EXPECT_EQ(bondsOfKind(w, "fibre"), bondsOfKind(narrow.world, "fibre"));
}

// interface_area = "matched": the fibre-matrix bonds' areas add up to the
// quarter interface's, pi d_f L_e / 4, and each bond's stiffnesses and
// strengths scale with its area by the one factor; Up_max (the fracture
// energy per area) and the other bonds are untouched.
TEST(BuildWorld3, MicrobondMatchedInterfaceCoversTheInterfaceOnce) {
  const std::string file = std::string(DEBOND_RUNS_TEST_DIR) + "/microbond3d-coarse.toml";
  auto build = [&](const std::vector<std::string>& sets) {
    const ParseResult parsed = parseScenario(file, sets);
    EXPECT_TRUE(parsed.scenario.has_value());
    return buildWorld3(*parsed.scenario);
  };
  const BuildResult3 plain = build({});
  const BuildResult3 matched = build({"microbond.interface_area=\"matched\""});
  ASSERT_TRUE(plain.errors.empty() && matched.errors.empty()) << allErrors(matched);
  const auto& a = std::get<BondStore<SofteningBond3, BondState3>>(plain.world.bonds);
  const auto& b = std::get<BondStore<SofteningBond3, BondState3>>(matched.world.bonds);
  ASSERT_EQ(a.size(), b.size());
  const Real target = 0.25 * kPi * 2 * 14.17e-6 * 80e-6;
  Real before = 0, after = 0;
  std::size_t interface = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const bool isInterface = plain.world.bondKindNames.at(a.kind[k]) == "interface";
    if (!isInterface) {
      EXPECT_EQ(a.coeffs[k].kn, b.coeffs[k].kn);
      EXPECT_EQ(a.coeffs[k].fnc, b.coeffs[k].fnc);
      continue;
    }
    ++interface;
    before += a.coeffs[k].area;
    after += b.coeffs[k].area;
  }
  ASSERT_GT(interface, 20u);
  EXPECT_NEAR(after, target, 1e-12 * target);
  const Real s = target / before;
  EXPECT_LT(before, target);  // the bonds alone cover only part of it
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (plain.world.bondKindNames.at(a.kind[k]) != "interface") continue;
    EXPECT_NEAR(b.coeffs[k].kn, s * a.coeffs[k].kn, 1e-12 * b.coeffs[k].kn);
    EXPECT_NEAR(b.coeffs[k].ks, s * a.coeffs[k].ks, 1e-12 * b.coeffs[k].ks);
    EXPECT_NEAR(b.coeffs[k].fnc, s * a.coeffs[k].fnc, 1e-12 * b.coeffs[k].fnc);
    EXPECT_NEAR(b.coeffs[k].fsc, s * a.coeffs[k].fsc, 1e-12 * b.coeffs[k].fsc);
    EXPECT_EQ(b.coeffs[k].upMax, a.coeffs[k].upMax);
  }
  const ParseResult def = parseScenario(file, {"microbond.interface_area=\"matched\""});
  ASSERT_TRUE(def.scenario.has_value());
  EXPECT_NEAR(interfaceCoverage(matched.world, def.scenario->microbond).fraction, 1, 1e-12);
  EXPECT_NEAR(interfaceCoverage(plain.world, def.scenario->microbond).fraction, before / target,
              1e-12);
}

// The fibre's bonds are unbreakable unless the scenario says
// microbond.fibre_breaks = true: the fibre-fibre rule's strengths become
// infinite and its stiffness is untouched; the other rules keep theirs.
TEST(BuildWorld3, MicrobondFibreBondsUnbreakableUnlessAsked) {
  const std::string file = std::string(DEBOND_RUNS_TEST_DIR) + "/microbond3d-coarse.toml";
  auto ruleOf = [&](const std::vector<std::string>& overrides, const std::string& groups) {
    const ParseResult parsed = parseScenario(file, overrides);
    EXPECT_TRUE(parsed.scenario.has_value());
    const ScenarioDef def = expandMicrobond3(*parsed.scenario);
    for (const BondDef& rule : def.bonds)
      if (rule.groupA + "-" + rule.groupB == groups) return rule;
    ADD_FAILURE() << "no " << groups << " rule";
    return BondDef{};
  };
  const BondDef givenRule = ruleOf({"microbond.fibre_breaks=true"}, "fibre-fibre");
  const BondDef heldRule = ruleOf({}, "fibre-fibre");
  ASSERT_TRUE(std::holds_alternative<ParallelBond::Params>(givenRule.params));
  ASSERT_TRUE(std::holds_alternative<ParallelBond::Params>(heldRule.params));
  const auto& given = std::get<ParallelBond::Params>(givenRule.params);
  const auto& held = std::get<ParallelBond::Params>(heldRule.params);
  EXPECT_DOUBLE_EQ(given.tensileStrength, 2e9);
  EXPECT_DOUBLE_EQ(given.shearStrength, 2e9);
  EXPECT_TRUE(std::isinf(held.tensileStrength) && held.tensileStrength > 0);
  EXPECT_TRUE(std::isinf(held.shearStrength) && held.shearStrength > 0);
  EXPECT_EQ(held.modulus, given.modulus);
  EXPECT_EQ(held.stiffnessRatio, given.stiffnessRatio);
  // The matrix and interface rules are the same either way.
  for (const char* other : {"matrix-matrix", "fibre-matrix"})
    EXPECT_TRUE(ruleOf({}, other) == ruleOf({"microbond.fibre_breaks=true"}, other)) << other;
}

}  // namespace
}  // namespace debond
