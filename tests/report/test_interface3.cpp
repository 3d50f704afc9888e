// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The fibre-matrix interface reports of a sphere world (report/interface3.h)
// on small synthetic worlds whose bond forces are set by hand: the angle
// convention, the tractions and their signs, the area-weighted debonded
// fraction, the binned shear stress against a uniform traction, the
// Cox / Greszczuk curve against its closed-form properties, and the picture
// files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/csv_writer.h"
#include "report/interface3.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

/// A fresh scratch folder per test, removed at its end unless
/// DEBOND_KEEP_TEST_FILES is set (to look at the pictures).
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_path = fs::temp_directory_path() /
             ("debond_interface3_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(m_path);
    fs::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ec;
    if (std::getenv("DEBOND_KEEP_TEST_FILES") == nullptr) fs::remove_all(m_path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  fs::path operator/(const std::string& name) const { return m_path / name; }

 private:
  fs::path m_path;
};

constexpr Real kRf = 5e-6;  // fibre sphere radius = fibre radius (unit: m)

Vec3 radial(Real thetaDeg) {
  const Real t = thetaDeg * kPi / 180;
  return {0, std::cos(t), std::sin(t)};
}

/// A softening bond between tags p and q (kind "interface"), returns its index.
std::size_t addSoftening(World3& w, std::uint32_t p, std::uint32_t q) {
  SofteningBond::Params sp;
  sp.normalStiffness = 1e6;
  sp.tensileStrength = 1;
  sp.shearStrength = 1;
  sp.maxPlasticDisp = 1e-7;
  w.addBond<SofteningBond3>(p, q, sp, w.bondKind("interface"));
  return std::get<BondStore<SofteningBond3, BondState3>>(w.bonds).size() - 1;
}

BondState3& softeningState(World3& w, std::size_t b) {
  return std::get<BondStore<SofteningBond3, BondState3>>(w.bonds).state[b];
}

TEST(InterfaceBonds, AngleIsAtan2OfZAndYOfTheContactPointInDegrees) {
  World3 w;
  const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
  const Real rm = 2e-6;
  const std::uint32_t f = w.particles.add({3e-6, 0, 0}, kRf, 2500, 1, fibre);
  const Real angles[] = {0, 30, 90, 135, 180, -90, -45};
  for (const Real a : angles) {
    const std::uint32_t m =
        w.particles.add(Vec3{3e-6, 0, 0} + (kRf + rm) * radial(a), rm, 1200, 1, matrix);
    // Alternate which end is the fibre: the groups decide, not the order.
    if (int(a) % 2 == 0)
      addSoftening(w, f, m);
    else
      addSoftening(w, m, f);
  }
  // A matrix-matrix bond is not an interface bond.
  const std::uint32_t m1 = w.particles.add({40e-6, 0, 0}, rm, 1200, 1, matrix);
  const std::uint32_t m2 = w.particles.add({40e-6 + 2 * rm, 0, 0}, rm, 1200, 1, matrix);
  addSoftening(w, m1, m2);

  const std::vector<InterfaceBond> bonds = interfaceBonds(w);
  ASSERT_EQ(bonds.size(), std::size(angles));
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    EXPECT_NEAR(bonds[k].thetaDeg, angles[k], 1e-9) << k;
    EXPECT_NEAR(bonds[k].x, 3e-6, 1e-18);
    // Touching spheres: the contact point is on the fibre surface.
    EXPECT_NEAR(std::hypot(bonds[k].point.y, bonds[k].point.z), kRf, 1e-12 * kRf);
    EXPECT_EQ(bonds[k].fibreTag, f);
    // The softening bond's area: pi ((Ri + Rj) / 2)^2.
    EXPECT_DOUBLE_EQ(bonds[k].area, kPi * 0.25 * (kRf + rm) * (kRf + rm));
  }
  // The axis may lie off the origin: the point (y, z) = (r_f, 0) seen from
  // an axis at (0, -r_f) lies at 45 degrees.
  const std::vector<InterfaceBond> shifted = interfaceBonds(w, "fibre", "matrix", {0, -kRf});
  EXPECT_NEAR(shifted[0].thetaDeg, 45, 1e-9);
  std::printf("[ interface ] theta of bonds placed at 0, 30, 90, 135, 180, -90, -45 deg: ");
  for (const InterfaceBond& b : bonds) std::printf("%.6f ", b.thetaDeg);
  std::printf("\n");
  EXPECT_THROW(interfaceBonds(w, "fibre", "droplet"), std::invalid_argument);
}

TEST(InterfaceBonds, TractionsResolveTheForceOnTheFibreOnTheAxisAndTheRadius) {
  World3 w;
  const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
  const std::uint32_t f = w.particles.add({0, 0, 0}, kRf, 2500, 1, fibre);
  const Vec3 er = radial(60);
  const std::uint32_t mA = w.particles.add(2 * kRf * er, kRf, 1200, 1, matrix);
  const std::uint32_t mB = w.particles.add(-2 * kRf * er, kRf, 1200, 1, matrix);
  const std::size_t a = addSoftening(w, f, mA);  // fibre is i: n = +e_r
  const std::size_t b = addSoftening(w, mB, f);  // fibre is j: n = from mB to f = +e_r(240)
  const Real fn = 3e-3, fs = 2e-3;               // compressive normal, shear (unit: N)
  // Bond a: force on j (matrix) = Fn n + Fs; give Fs = -fs e_x, so the fibre
  // (i) gets -Fn e_r + fs e_x: pushed towards +x, pressed inwards.
  softeningState(w, a).normal = fn;
  softeningState(w, a).normalDir = er;
  softeningState(w, a).shear = {-fs, 0, 0};
  // Bond b: the fibre is j and gets Fn n + Fs with n = +e_r(60) (from mB at
  // 240 degrees to the fibre): with Fs = +fs e_x the same tractions.
  softeningState(w, b).normal = fn;
  softeningState(w, b).normalDir = er;
  softeningState(w, b).shear = {fs, 0, 0};
  const std::vector<InterfaceBond> bonds = interfaceBonds(w);
  ASSERT_EQ(bonds.size(), 2u);
  const Real area = kPi * kRf * kRf;
  for (const InterfaceBond& ib : bonds) {
    EXPECT_NEAR(ib.axialForce, fs, 1e-18);
    EXPECT_NEAR(ib.shearTraction, fs / area, 1e-9 * fs / area);
    EXPECT_NEAR(ib.normalTraction, -fn / area, 1e-9 * fn / area);  // a pressure: < 0
  }
  EXPECT_NEAR(bonds[0].thetaDeg, 60, 1e-9);
  EXPECT_NEAR(bonds[1].thetaDeg, -120, 1e-9);
  std::printf(
      "[ interface ] Fs = %g N towards +x on the fibre over A = %.4e m^2: tau = %.6e Pa "
      "(closed form %.6e); Fn = %g N compressive: sigma_r = %.6e Pa (%.6e)\n",
      fs, area, bonds[0].shearTraction, fs / area, fn, bonds[0].normalTraction, -fn / area);
}

/// The engine's own force on the fibre sphere, after a few steps of the fibre
/// pulled towards -x past a matrix sphere bonded to it at theta = 0 (either
/// end first): the traction's sign says the interface resists the pull.
TEST(InterfaceBonds, ForceOnFibreIsTheEnginesAndResistsAPullTowardsMinusX) {
  for (const bool fibreFirst : {true, false}) {
    World3 w;
    const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
    LinearContactParams law;
    law.normalStiffness = 1e6;
    w.setContactLawAll(law);
    const Real r = 2e-6;
    const Vec3 fibreAt{0, 0, 0}, matrixAt{0, 2 * r * (1 + 1e-6), 0};
    const std::uint32_t f = fibreFirst ? w.particles.add(fibreAt, r, 2500, 1, fibre)
                                       : w.particles.add(matrixAt, r, 1200, 1, matrix);
    const std::uint32_t m = fibreFirst ? w.particles.add(matrixAt, r, 1200, 1, matrix)
                                       : w.particles.add(fibreAt, r, 2500, 1, fibre);
    SofteningBond::Params sp;
    sp.normalStiffness = 1e6;
    sp.tensileStrength = 1;
    sp.shearStrength = 1;
    sp.maxPlasticDisp = 1e-6;
    w.addBond<SofteningBond3>(f, m, sp, w.bondKind("interface"));
    for (std::uint32_t p = 0; p < 2; ++p) {
      w.particles.fixity[p] = kFixVx | kFixVy | kFixVz | kFixWx | kFixWy | kFixWz;
      w.particles.fixedVel[p] = {};
      w.particles.fixedSpin[p] = {};
    }
    const std::uint32_t fibreIndex = w.particles.indexOf(fibreFirst ? f : m);
    w.particles.fixedVel[fibreIndex] = {-1e-3, 0, 0};
    ASSERT_TRUE(initialize(w).empty());
    for (int k = 0; k < 50; ++k) ASSERT_EQ(step(w) & kStepFailure, 0u);
    const std::vector<InterfaceBond> bonds = interfaceBonds(w);
    ASSERT_EQ(bonds.size(), 1u);
    const Vec3 engine = w.particles.force[fibreIndex];
    EXPECT_NEAR(length(bonds[0].forceOnFibre - engine), 0, 1e-12 * length(engine));
    EXPECT_GT(engine.x, 0);  // the bond holds the fibre back
    EXPECT_GT(bonds[0].shearTraction, 0);
    EXPECT_NEAR(bonds[0].thetaDeg, 0, 1e-3);
    std::printf(
        "[ interface ] fibre %s, pulled to -x: engine force on it (%.4e, %.4e, %.4e) N, "
        "reported (%.4e, %.4e, %.4e) N, tau = %.4e Pa\n",
        fibreFirst ? "first" : "second", engine.x, engine.y, engine.z, bonds[0].forceOnFibre.x,
        bonds[0].forceOnFibre.y, bonds[0].forceOnFibre.z, bonds[0].shearTraction);
  }
}

/// A quarter model of a straight fibre: kFibre fibre spheres of radius kRf on
/// the x axis, touching, at x = (2k + 1) kRf; around each, kRing matrix spheres
/// at angles (m + 1/2) 90 / kRing degrees, each bonded to it by a parallel bond
/// of radius multiplier lambda = sqrt(2 (pi / 2) / (pi kRing)), so that the bond
/// areas of one fibre sphere, kRing pi (lambda kRf)^2 = pi kRf^2, tile its slice of
/// the quarter interface, kRf (pi / 2) 2 kRf.
constexpr int kFibre = 10, kRing = 4;

World3 quarterFibre(Real traction) {
  World3 w;
  const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
  ParallelBond::Params pb;
  pb.normalStiffness = 1e12;
  pb.tensileStrength = 1e9;
  pb.shearStrength = 1e9;
  pb.radiusMultiplier = std::sqrt(2 * (kPi / 2) / (kPi * kRing));
  auto& store = std::get<BondStore<ParallelBond3, BondState3>>(w.bonds);
  for (int k = 0; k < kFibre; ++k) {
    const Vec3 c{(2 * k + 1) * kRf, 0, 0};
    const std::uint32_t f = w.particles.add(c, kRf, 2500, 1, fibre);
    for (int m = 0; m < kRing; ++m) {
      const Vec3 er = radial((m + 0.5) * 90.0 / kRing);
      const std::uint32_t q = w.particles.add(c + 2 * kRf * er, kRf, 1200, 1, matrix);
      w.addBond<ParallelBond3>(f, q, pb, w.bondKind("interface"));
      // Fibre is i: it gets -(Fn n + Fs); Fs = -tau A e_x pushes it to +x.
      const Real area = kPi * pb.radiusMultiplier * pb.radiusMultiplier * kRf * kRf;
      store.state.back().normalDir = er;
      store.state.back().shear = {-traction * area, 0, 0};
    }
  }
  return w;
}

ShearProfileOptions quarterOptions() {
  ShearProfileOptions o;
  o.xEntry = 0;
  o.embeddedLength = 2 * kFibre * kRf;
  o.bins = kFibre;
  o.fibreRadius = kRf;
  o.angularCoverage = kPi / 2;
  return o;
}

TEST(InterfaceProfile, AUniformAxialTractionGivesAFlatProfileEqualToIt) {
  const Real traction = 20e6;  // 20 MPa
  World3 w = quarterFibre(traction);
  const std::vector<InterfaceBond> bonds = interfaceBonds(w);
  ASSERT_EQ(bonds.size(), std::size_t(kFibre * kRing));
  const Real lambda2 = 2 * (kPi / 2) / (kPi * kRing);
  for (const InterfaceBond& b : bonds) {
    EXPECT_NEAR(b.area, kPi * lambda2 * kRf * kRf, 1e-12 * kRf * kRf);  // pi Rb^2
    EXPECT_NEAR(b.shearTraction, traction, 1e-9 * traction);
    EXPECT_GE(b.thetaDeg, 0);
    EXPECT_LE(b.thetaDeg, 90);
  }
  // Yielding bonds carry load: they count; broken ones (no force) do not.
  auto& store = std::get<BondStore<ParallelBond3, BondState3>>(w.bonds);
  store.state[5].status = BondStatus::Yielded;
  std::vector<InterfaceBond> withYield = interfaceBonds(w);
  const std::vector<ShearProfileBin> p = shearProfile(withYield, quarterOptions());
  ASSERT_EQ(p.size(), std::size_t(kFibre));
  Real worst = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(p[k].tau, traction, 1e-12 * traction) << "bin " << k;
    EXPECT_EQ(p[k].bonds, std::uint32_t(kRing));
    EXPECT_NEAR(p[k].xFrom, 2 * kRf * Real(k), 1e-18);
    EXPECT_NEAR(p[k].xTo, 2 * kRf * Real(k + 1), 1e-18);
    // The bonds' area equals the geometric interface area of the bin.
    EXPECT_NEAR(p[k].bondArea, kRf * (kPi / 2) * 2 * kRf, 1e-12 * kRf * kRf);
    worst = std::max(worst, std::abs(p[k].tau / traction - 1));
  }
  std::printf("[ interface ] uniform 20 MPa over %d bins: max |tau/20 MPa - 1| = %.3e\n", kFibre,
              worst);
  // Break the 4 bonds of bin 3 (as the engine does: force cleared).
  for (int m = 0; m < kRing; ++m) {
    store.state[std::size_t(3 * kRing + m)].status = BondStatus::Broken;
    store.state[std::size_t(3 * kRing + m)].shear = {};
  }
  const std::vector<ShearProfileBin> q = shearProfile(interfaceBonds(w), quarterOptions());
  EXPECT_EQ(q[3].tau, 0);
  EXPECT_EQ(q[3].bonds, 0u);
  EXPECT_NEAR(q[4].tau, traction, 1e-12 * traction);
  // The same bonds over a full-model coverage read a quarter of it.
  ShearProfileOptions full = quarterOptions();
  full.angularCoverage = 2 * kPi;
  EXPECT_NEAR(shearProfile(interfaceBonds(w), full)[0].tau, 0.25 * traction, 1e-12 * traction);
  ShearProfileOptions bad = quarterOptions();
  bad.bins = 0;
  EXPECT_THROW(shearProfile(bonds, bad), std::invalid_argument);
  bad = quarterOptions();
  bad.angularCoverage = 7;
  EXPECT_THROW(shearProfile(bonds, bad), std::invalid_argument);
}

TEST(InterfaceProfile, WritesTheProfileAsCsvInMicrometresAndMegapascals) {
  ScratchDir dir;
  const std::vector<ShearProfileBin> p =
      shearProfile(interfaceBonds(quarterFibre(20e6)), quarterOptions());
  writeShearProfileCsv(dir / "tau.csv", p);
  std::ifstream in(dir / "tau.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "x_um,tau_MPa,bonds");
  // Bin 0: centre kRf = 5 um, 20 MPa, 4 bonds.
  double x = 0, tau = 0, n = 0;
  ASSERT_EQ(std::sscanf(first.c_str(), "%lf,%lf,%lf", &x, &tau, &n), 3) << first;
  EXPECT_NEAR(x, 5, 1e-9);
  EXPECT_NEAR(tau, 20, 1e-9);
  EXPECT_EQ(n, 4);
  EXPECT_EQ(CsvWriter::countRows(dir / "tau.csv"), kFibre);
}

TEST(InterfaceFraction, IsBrokenAreaOverInterfaceAreaNotABondCount) {
  World3 w;
  const std::int32_t fibre = w.group("fibre"), matrix = w.group("matrix");
  const std::uint32_t f = w.particles.add({0, 0, 0}, kRf, 2500, 1, fibre);
  // Three matrix spheres of radii 1, 2, 3 um; softening areas pi ((r_f + r) / 2)^2.
  const Real radii[] = {1e-6, 2e-6, 3e-6};
  std::vector<std::size_t> idx;
  for (int k = 0; k < 3; ++k)
    idx.push_back(addSoftening(
        w, f, w.particles.add((kRf + radii[k]) * radial(30.0 * k), radii[k], 1200, 1, matrix)));
  auto area = [](Real r) { return kPi * 0.25 * (kRf + r) * (kRf + r); };
  EXPECT_EQ(debondedFraction(interfaceBonds(w)), 0);
  softeningState(w, idx[2]).status = BondStatus::Broken;
  softeningState(w, idx[0]).status = BondStatus::Yielded;  // yielding is not debonded
  const Real expected = area(3e-6) / (area(1e-6) + area(2e-6) + area(3e-6));
  const Real got = debondedFraction(interfaceBonds(w));
  EXPECT_NEAR(got, expected, 1e-15);
  EXPECT_NE(got, 1.0 / 3.0);
  for (const std::size_t b : idx) softeningState(w, b).status = BondStatus::Broken;
  EXPECT_EQ(debondedFraction(interfaceBonds(w)), 1);
  EXPECT_EQ(debondedFraction({}), 0);
  std::printf("[ interface ] one broken bond of 3 (largest): fraction %.15f, closed form %.15f\n",
              got, expected);
  // Quarter fibre: 3 of 40 equal bonds broken is 3/40.
  World3 q = quarterFibre(1e6);
  auto& store = std::get<BondStore<ParallelBond3, BondState3>>(q.bonds);
  for (const int b : {0, 17, 39}) store.state[std::size_t(b)].status = BondStatus::Broken;
  EXPECT_NEAR(debondedFraction(interfaceBonds(q)), 3.0 / 40.0, 1e-15);
}

// --- the Cox / Greszczuk shear-lag curve ---------------------------------

/// 2 pi r_f times the integral of tau over [0, L] by Simpson's rule.
Real carriedLoad(Real force, Real beta, Real rf, Real L, int intervals) {
  const Real h = L / intervals;
  Real sum = shearLagTau(force, beta, rf, L, 0) + shearLagTau(force, beta, rf, L, L);
  for (int k = 1; k < intervals; ++k)
    sum += (k % 2 ? 4 : 2) * shearLagTau(force, beta, rf, L, h * k);
  return 2 * kPi * rf * sum * h / 3;
}

TEST(ShearLag, TheCurveCarriesTheWholeLoadOverTheEmbeddedLength) {
  const Real F = 0.3, rf = 14.17e-6, L = 366.7e-6;
  for (const Real betaL : {1e-3, 0.5, 3.0, 10.0, 30.0}) {
    const Real beta = betaL / L;
    const Real load = carriedLoad(F, beta, rf, L, 40000);
    EXPECT_NEAR(load / F, 1, 1e-9) << "beta L = " << betaL;
    // The closed-form bin mean integrates to the same over bins.
    Real binned = 0;
    for (int k = 0; k < 7; ++k)
      binned += shearLagMeanTau(F, beta, rf, L, L * k / 7, L * (k + 1) / 7) * L / 7;
    EXPECT_NEAR(2 * kPi * rf * binned / F, 1, 1e-12) << "beta L = " << betaL;
    std::printf(
        "[ shear lag ] beta L = %-6g: 2 pi r_f int tau dx / F - 1 = %+.3e (Simpson), "
        "%+.3e (bin means)\n",
        betaL, load / F - 1, 2 * kPi * rf * binned / F - 1);
  }
}

TEST(ShearLag, SmallBetaLIsUniformLargeBetaLIsExponential) {
  const Real F = 0.3, rf = 14.17e-6, L = 366.7e-6;
  const Real uniform = F / (2 * kPi * rf * L);
  for (const Real x : {0.0, 0.3 * L, L}) {
    EXPECT_NEAR(shearLagTau(F, 0, rf, L, x), uniform, 1e-15 * uniform);
    EXPECT_NEAR(shearLagTau(F, 1e-9 / L, rf, L, x), uniform, 1e-8 * uniform);
    EXPECT_NEAR(shearLagTau(F, 1e-300, rf, L, x), uniform, 1e-12 * uniform);
  }
  EXPECT_NEAR(shearLagMeanTau(F, 0, rf, L, 0.2 * L, 0.3 * L), uniform, 1e-12 * uniform);
  EXPECT_NEAR(shearLagMeanTau(F, 1e-9 / L, rf, L, 0.2 * L, 0.3 * L), uniform, 1e-7 * uniform);
  for (const Real betaL : {50.0, 800.0}) {  // cosh(800) overflows a double
    const Real beta = betaL / L;
    for (const Real x : {0.0, 0.01 * L, 0.1 * L, 0.5 * L}) {
      const Real expo = F * beta * std::exp(-beta * x) / (2 * kPi * rf);
      const Real tau = shearLagTau(F, beta, rf, L, x);
      ASSERT_TRUE(std::isfinite(tau));
      EXPECT_NEAR(tau, expo, 1e-12 * F * beta / (2 * kPi * rf)) << betaL << " " << x;
    }
  }
}

TEST(ShearLag, BetaFromTheModuliAndTheEquivalentCylinderOfAnEllipsoid) {
  // G_m = 1, E_f = 2, r_f = 1, R_m = e (ln = 1), E_f A_f = E_m A_m (A_f = pi):
  // beta^2 = 2 / (2 * 1 * 1) * (1 + 1) = 2.
  ShearLagModel m;
  m.fibreModulus = 2;
  m.fibreRadius = 1;
  m.matrixShearModulus = 1;
  m.matrixRadius = std::exp(1.0);
  m.matrixModulus = 1;
  m.matrixArea = 2 * kPi;
  EXPECT_NEAR(shearLagBeta(m), std::sqrt(2.0), 1e-14);
  m.matrixRadius = 0.5;
  EXPECT_THROW(shearLagBeta(m), std::invalid_argument);
  // The equivalent cylinder holds the droplet's volume: pi R_m^2 L = 4/3 pi (L/2) b^2.
  const Real b = 143.3e-6, rf = 14.17e-6, L = 366.7e-6;
  const EquivalentCylinder c = ellipsoidEquivalentCylinder(b, rf);
  EXPECT_NEAR(kPi * c.radius * c.radius * L, 4.0 / 3.0 * kPi * (L / 2) * b * b, 1e-12 * b * b * L);
  EXPECT_NEAR(c.area, kPi * (c.radius * c.radius - rf * rf), 1e-24);
  EXPECT_THROW(ellipsoidEquivalentCylinder(rf, rf), std::invalid_argument);
}

TEST(ShearLag, ShapeComparisonUsesTheMiddleEightyPercentAfterNormalising) {
  const Real L = 366.7e-6, beta = 4 / L;
  const int n = 20;
  std::vector<ShearProfileBin> p(n);
  for (int k = 0; k < n; ++k) {
    p[k].xFrom = L * k / n;
    p[k].xTo = L * (k + 1) / n;
    p[k].tau = 3.7e6 * shearLagMeanTau(1, beta, 1, L, p[k].xFrom, p[k].xTo);  // any scale
  }
  ShapeComparison r = compareWithShearLag(p, beta, L);
  EXPECT_EQ(r.binsCompared, 16);  // centres 0.125 L .. 0.875 L
  EXPECT_LT(r.maxRelativeDeviation, 1e-12);
  // Bins outside the middle 80 % do not count.
  p[0].tau *= 10;
  p[n - 1].tau *= 0.1;
  EXPECT_LT(compareWithShearLag(p, beta, L).maxRelativeDeviation, 1e-12);
  // One middle bin 10 % high: after normalising, it reads 1.1 cbar / mbar - 1.
  const int k = 9;
  Real cbar = 0;
  for (int j = 2; j < n - 2; ++j) cbar += shearLagMeanTau(1, beta, 1, L, p[j].xFrom, p[j].xTo);
  const Real ck = shearLagMeanTau(1, beta, 1, L, p[k].xFrom, p[k].xTo);
  const Real mbar = cbar + 0.1 * ck;  // sums over the 16 bins
  p[k].tau *= 1.1;
  r = compareWithShearLag(p, beta, L);
  const Real expected = std::max(std::abs(1.1 * cbar / mbar - 1), std::abs(cbar / mbar - 1));
  EXPECT_NEAR(r.maxRelativeDeviation, expected, 1e-12);
  EXPECT_NEAR(r.atX, 0.5 * (p[k].xFrom + p[k].xTo), 1e-18);
  std::printf(
      "[ shear lag ] one bin of 16 10 %% high: max shape deviation %.6f (closed form "
      "%.6f)\n",
      r.maxRelativeDeviation, expected);
}

// --- the unrolled picture --------------------------------------------------

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(InterfacePicture, WritesPngAndSvgAndNeverOverwrites) {
  ScratchDir dir;
  World3 w = quarterFibre(1e6);
  auto& store = std::get<BondStore<ParallelBond3, BondState3>>(w.bonds);
  for (int b = 0; b < 8; ++b) store.state[std::size_t(b)].status = BondStatus::Broken;
  for (int b = 8; b < 14; ++b) store.state[std::size_t(b)].status = BondStatus::Yielded;
  const std::vector<InterfaceBond> bonds = interfaceBonds(w);
  InterfacePictureOptions o;
  o.thetaMinDeg = 0;
  o.thetaMaxDeg = 90;
  o.widthPx = 900;
  o.heightPx = 400;
  const fs::path png = dir / "interface.png", svg = dir / "interface.svg";
  writeInterfacePicture(bonds, png, svg, "interface, quarter model", o);
  const std::string pngBytes = readAll(png), svgBytes = readAll(svg);
  ASSERT_GT(pngBytes.size(), 24u);
  EXPECT_EQ(pngBytes.substr(1, 3), "PNG");
  // IHDR: width and height, big-endian, at bytes 16 and 20.
  auto be32 = [&](std::size_t at) {
    const auto* u = reinterpret_cast<const unsigned char*>(pngBytes.data() + at);
    return (u[0] << 24) | (u[1] << 16) | (u[2] << 8) | u[3];
  };
  EXPECT_EQ(be32(16), 900);
  EXPECT_EQ(be32(20), 400);
  EXPECT_NE(svgBytes.find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "interface.png.part"));
  EXPECT_FALSE(fs::exists(dir / "interface.svg.part"));
  // A second picture to the same names is refused; the files keep their bytes.
  std::vector<InterfaceBond> other = bonds;
  for (InterfaceBond& b : other) b.status = BondStatus::Broken;
  EXPECT_THROW(writeInterfacePicture(other, png, svg, "again", o), std::runtime_error);
  EXPECT_EQ(readAll(png), pngBytes);
  EXPECT_EQ(readAll(svg), svgBytes);
  // Only the SVG exists: the PNG is not written either.
  const fs::path png2 = dir / "second.png";
  EXPECT_THROW(writeInterfacePicture(other, png2, svg, "again", o), std::runtime_error);
  EXPECT_FALSE(fs::exists(png2));
  // Without an SVG path only the PNG; a bad range is refused.
  writeInterfacePicture(other, png2, {}, "", o);
  EXPECT_TRUE(fs::exists(png2));
  o.thetaMaxDeg = o.thetaMinDeg;
  EXPECT_THROW(writeInterfacePicture(other, dir / "bad.png", {}, "", o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  std::printf("[ interface ] picture: PNG %zu bytes, SVG %zu bytes, rewrite refused\n",
              pngBytes.size(), svgBytes.size());
}

}  // namespace
}  // namespace debond
