// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D laws (docs/models.md, "3D laws") against closed forms written out
// here: a pair turned through a full turn with prescribed kinematics keeps
// its stored force and moment, the parallel bond's four springs and its
// stress criteria, the contact bond's strengths, the softening bond's work to
// break G A in pure and mixed modes, and the 3D linear contact's cap,
// friction work and stiffness. Work is summed here independently
// (trapezoidal rule on the returned forces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "laws/contact_frame3.h"
#include "laws/law_table.h"
#include "laws/linear_slip3.h"

namespace debond {
namespace {

constexpr Real kR = 1e-6;  // sphere radius (m)
constexpr Real kDeg = kPi / 180;

Vec3 unit(Vec3 v) { return (1 / length(v)) * v; }

/// The rotation of v about the unit axis u by angle a (independent of the frame's carry).
Vec3 rotated(Vec3 v, Vec3 u, Real a) { return rotateAbout(v, u, std::cos(a), std::sin(a)); }

/// A frame along x with given increments and no rotation of the plane.
ContactFrame3 frame3(Real dUn, Vec3 dUs, Vec3 dTheta = {}) {
  ContactFrame3 f{};
  f.n = {1, 0, 0};
  f.distance = 2 * kR;
  f.armI = f.armJ = kR;
  f.dUn = dUn;
  f.dUs = dUs;
  f.dTheta = dTheta;
  setCarry(f, f.n, {}, 0);
  return f;
}

// --- The frame ---------------------------------------------------------

TEST(Frame3, RelativeVelocityAndMomentBalanceMatchTheDefinitions) {
  const Vec3 xi{0.1e-6, -0.2e-6, 0.3e-6}, xj{1.9e-6, 0.4e-6, -0.2e-6};
  const Real ri = 1.1e-6, rj = 0.9e-6, dt = 1e-9;
  const Vec3 vi{0.3, -0.1, 0.2}, vj{-0.2, 0.5, 0.1}, wi{1e5, -2e5, 3e5}, wj{-4e5, 1e5, 2e5};
  const ContactFrame3 f = sphereFrame(xi, xj, ri, rj, vi, vj, wi, wj, dt, {});
  // v_rel from its definition, with the contact point.
  const Vec3 vrel = (vj + cross(wj, f.xc - xj)) - (vi + cross(wi, f.xc - xi));
  const Vec3 dUs = (vrel - dot(vrel, f.n) * f.n) * dt;
  std::printf("dUn %.6e (def %.6e), |dUs| %.6e (def %.6e)\n", f.dUn, -dot(vrel, f.n) * dt,
              length(f.dUs), length(dUs));
  EXPECT_NEAR(f.dUn, -dot(vrel, f.n) * dt, 1e-12 * length(vrel) * dt);
  EXPECT_NEAR(length(f.dUs - dUs), 0, 1e-12 * length(vrel) * dt);
  EXPECT_NEAR(dot(f.dUs, f.n), 0, 1e-14 * length(vrel) * dt);
  // Total force and angular momentum about the origin balance.
  const FrameForce3 q{2.0, {0, 0.7, -0.3}, {1e-7, 2e-7, -3e-7}};
  FrameForce3 qp = q;
  qp.shear = q.shear - dot(q.shear, f.n) * f.n;  // a shear force lies in the plane
  const Vec3 fj = forceOnJ(f, qp);
  const Vec3 total = cross(xj, fj) + cross(xi, -fj) + momentOnJ(f, qp) + momentOnI(f, qp);
  std::printf("angular momentum balance residual %.3e N m\n", length(total));
  EXPECT_LT(length(total), 1e-15 * length(fj) * 1e-6);
  // The moment on j is (x_c - x_j) x F_j + M.
  const Vec3 mj = cross(f.xc - xj, fj) + qp.moment;
  EXPECT_LT(length(momentOnJ(f, qp) - mj), 1e-15 * length(fj) * 1e-6);
  // Two pressed spheres repel: compressive Fn pushes j away from i.
  EXPECT_GT(dot(forceOnJ(f, FrameForce3{1, {}, {}}), xj - xi), 0);
}

TEST(Frame3, CarryIsExactForLargeAndAntiparallelTilts) {
  ContactFrame3 f{};
  const Vec3 nOld = unit({1, 2, 3});
  const Vec3 axis = unit(cross(nOld, {0, 0, 1}));
  f.n = rotated(nOld, axis, 2.0);  // a large tilt
  setCarry(f, nOld, {}, 0);
  const Vec3 v = cross(nOld, {1, 0, 0});  // in the old plane
  const Vec3 carried = carry(f, v);
  const Vec3 expected = rotated(v, axis, 2.0);
  std::printf("tilt 2 rad: error %.3e\n", length(carried - expected) / length(v));
  EXPECT_LT(length(carried - expected), 1e-14 * length(v));
  // Antiparallel: the carried vector keeps its length and lies in the plane.
  f.n = -nOld;
  setCarry(f, nOld, {}, 0);
  const Vec3 flipped = carry(f, v);
  EXPECT_NEAR(length(flipped), length(v), 1e-14 * length(v));
  EXPECT_NEAR(dot(flipped, f.n), 0, 1e-14 * length(v));
  // No history (nOld zero) and no spin: the identity.
  f.n = nOld;
  setCarry(f, {}, {}, 0);
  EXPECT_EQ(carry(f, v), v - dot(v, nOld) * nOld);
}

TEST(Frame3, CarryMatchesTheExactRotationsOnEveryPath) {
  // Tilts under a quarter turn (the unnormalised-axis form), above it (the
  // unit axis), spins by the series and by the library tangent: each carry
  // against the tilt about n_old x n by the angle between the normals, the
  // projection and the spin 2 atan(tan(theta / 2) (w . n) / |w|) about n.
  const Vec3 nOld = unit({1, 2, 3});
  const Vec3 axis = unit(cross(nOld, {0, 0, 1}));
  const Vec3 v = cross(nOld, {1, 0, 0});  // in the old plane
  for (Real tilt : {1e-9, 1e-4, 0.3, 1.2, 2.5}) {
    for (Real spinStep : {0.0, 1e-5, 1e-3, 0.05, 0.5}) {
      ContactFrame3 f{};
      f.n = rotated(nOld, axis, tilt);
      const Vec3 w = Vec3{0.3, -0.8, 0.5};  // rad/s, with dt below: |w| dt = spinStep
      const Real dt = spinStep / length(w);
      setCarry(f, nOld, w, dt);
      const Real phi = spinStep > 0 ? spinAbout(f.n, w, dt) : 0;
      const Vec3 tilted = rotated(v, axis, tilt);
      const Vec3 expected = rotated(tilted - dot(tilted, f.n) * f.n, f.n, phi);
      const Real err = length(carry(f, v) - expected) / length(v);
      EXPECT_LT(err, 4e-15) << "tilt " << tilt << " spin " << spinStep;
    }
  }
  // A zero stored vector stays zero; the same normal is no tilt.
  ContactFrame3 f{};
  f.n = nOld;
  setCarry(f, nOld, {1, 2, 3}, 1e-3);
  EXPECT_FALSE(f.tilt);
  EXPECT_EQ(carry(f, {}), Vec3{});
}

// --- A full turn with prescribed kinematics ------------------------------

/// Turns the pair (i, j) rigidly about the oblique unit axis `u` at rate
/// `omega` through one turn in `steps` steps: positions rotated exactly,
/// v = W x r, w = W + extraSpin (rotated with the pair), not integrated.
/// Calls step(frame, k) and check(k, rotation angle) every step.
template <class Step, class Check>
void turnPair(int steps, Vec3 u, Real omega, Vec3 xi0, Vec3 xj0, Real r, Vec3 extraSpin0, Step step,
              Check check) {
  const Real dt = 2 * kPi / (omega * steps);
  const Vec3 w = omega * u;
  Vec3 nOld = unit(xj0 - xi0);
  for (int k = 1; k <= steps; ++k) {
    const Real a = omega * k * dt;
    const Vec3 xi = rotated(xi0, u, a), xj = rotated(xj0, u, a);
    const Vec3 spin = w + rotated(extraSpin0, u, a);
    const ContactFrame3 f =
        sphereFrame(xi, xj, r, r, cross(w, xi), cross(w, xj), spin, spin, dt, nOld);
    nOld = f.n;
    step(f);
    check(k, a);
  }
}

TEST(Rotation3, BondedPairTurnedAFullTurnKeepsForcesAndMoments) {
  ParallelBond3::Params p;
  p.normalStiffness = 1e17;
  p.tensileStrength = 1e12;  // never breaks here
  p.shearStrength = 1e12;
  const ParallelBond3::Coeffs c = ParallelBond3::derive(p, kR, kR);
  const Vec3 xi0{-kR, 0, 0}, xj0{kR, 0, 0};
  BondState3 s;
  s.normal = -0.3;  // some stretch, shear, twist and bending
  s.shear = {0, 0.2, -0.1};
  s.twist = 2e-7;
  s.bend = {0, -1e-7, 3e-7};
  s.normalDir = {1, 0, 0};
  const BondState3 s0 = s;
  const Vec3 u = unit({1, 2, 2});  // oblique axis: tilt and spin both act
  Real worstMag = 0, worstDir = 0;
  // The force and moment on j at the start, from the state's closed form.
  const Vec3 fj0 = -0.3 * Vec3{1, 0, 0} + s0.shear;
  const Vec3 mj0 = s0.twist * Vec3{1, 0, 0} + s0.bend - kR * cross({1, 0, 0}, s0.shear);
  Vec3 fj, mj;
  turnPair(
      2000, u, 1e6, xi0, xj0, kR, {},
      [&](const ContactFrame3& f) {
        const BondStepResult3 r = ParallelBond3::step(c, f, s);
        EXPECT_FALSE(r.broke);
        fj = forceOnJ(f, r.force);
        mj = momentOnJ(f, r.force);
      },
      [&](int, Real a) {
        // Seen in the frame turning with the pair: rotate back by -a.
        const Vec3 shear = rotated(s.shear, u, -a), bend = rotated(s.bend, u, -a);
        worstMag = std::max({worstMag, std::abs(length(fj) / length(fj0) - 1),
                             std::abs(length(mj) / length(mj0) - 1),
                             std::abs(length(s.shear) / length(s0.shear) - 1),
                             std::abs(length(s.bend) / length(s0.bend) - 1),
                             std::abs(s.twist / s0.twist - 1), std::abs(s.normal / s0.normal - 1)});
        worstDir = std::max({worstDir, length(shear - s0.shear) / length(s0.shear),
                             length(bend - s0.bend) / length(s0.bend),
                             length(rotated(fj, u, -a) - fj0) / length(fj0),
                             length(rotated(mj, u, -a) - mj0) / length(mj0)});
      });
  std::printf(
      "parallel bond, 2000 steps, one turn about (1,2,2)/3: magnitude error %.3e, "
      "direction error %.3e\n",
      worstMag, worstDir);
  EXPECT_LT(worstMag, 1e-9);
  EXPECT_LT(worstDir, 1e-6);
}

TEST(Rotation3, SlidingContactTurnedAFullTurnStaysAtTheCap) {
  const Real kn = 1e4, ks = 1e4, mu = 0.5, overlap = 1e-8;
  const Vec3 xi0{-(kR - overlap / 2), 0, 0}, xj0{kR - overlap / 2, 0, 0};
  const Vec3 u = unit({2, -1, 3});
  // Both spheres spin extra about z (normal to n): the contact slides along
  // +-y in the turning frame while the pair keeps its geometry.
  const Vec3 extra{0, 0, 2e4};
  Vec3 shear;
  const Real cap = mu * kn * overlap;
  Real worstMag = 0, worstDir = 0, friction = 0;
  int steps = 0;
  Vec3 dir0;
  turnPair(
      2000, u, 1e6, xi0, xj0, kR, extra,
      [&](const ContactFrame3& f) { friction += linearSlip3(kn, ks, mu, f, shear).frictionWork; },
      [&](int k, Real a) {
        if (k == 200) dir0 = rotated(unit(shear), u, -a);
        if (k > 200) {  // at the cap after the first slip
          worstMag = std::max(worstMag, std::abs(length(shear) / cap - 1));
          worstDir = std::max(worstDir, length(rotated(unit(shear), u, -a) - dir0));
        }
        ++steps;
      });
  std::printf(
      "sliding contact, one turn: |Fs|/(mu Fn) - 1 = %.3e, direction drift %.3e, "
      "friction work %.4e J\n",
      worstMag, worstDir, friction);
  EXPECT_LT(worstMag, 1e-9);
  EXPECT_LT(worstDir, 1e-6);
  // The slip is along (w x n)-ish: the force lies along -y in the turning frame
  // (the contact point of j moves along -(a w) x n = +y... resisted by -y).
  EXPECT_NEAR(std::abs(dir0.y), 1, 1e-6);
}

TEST(Rotation3, LinearisedCarryGrowsTheForce) {
  // The linearised update v + theta x v over one turn at N steps grows |v|
  // by about 2 pi^2 / N (docs/models.md, "3D laws"); the exact carry does not.
  const int steps = 2000;
  const Vec3 u = unit({1, 2, 2});
  const Real dtheta = 2 * kPi / steps;
  Vec3 v = cross(u, {1, 0, 0});
  const Real v0 = length(v);
  for (int k = 0; k < steps; ++k) v = v + cross(dtheta * u, v);
  const Real growth = length(v) / v0 - 1;
  std::printf("linearised update, one turn at %d steps: |F| grows by %.4e (2 pi^2/N = %.4e)\n",
              steps, growth, 2 * kPi * kPi / steps);
  EXPECT_NEAR(growth, 2 * kPi * kPi / steps, 0.01 * 2 * kPi * kPi / steps);
}

// --- Parallel bond -------------------------------------------------------

ParallelBond3::Params pbParams() {
  ParallelBond3::Params p;
  p.normalStiffness = 2e17;  // Pa/m
  p.stiffnessRatio = 2;
  p.tensileStrength = 100e6;
  p.shearStrength = 80e6;
  return p;
}

TEST(ParallelBond3, FourSpringsMatchTheClosedForms) {
  const ParallelBond3::Params p = pbParams();
  const ParallelBond3::Coeffs c = ParallelBond3::derive(p, kR, 2 * kR);
  const Real rb = kR, A = kPi * rb * rb, I = kPi * rb * rb * rb * rb / 4, J = 2 * I;
  const Real knb = 2e17, ksb = 1e17;
  const int n = 100;
  const Real u = 1e-12, th = 1e-7;
  BondState3 s;
  for (int k = 0; k < n; ++k) ParallelBond3::step(c, frame3(-u / n, {}), s);
  std::printf("axial: Fn %.6e, closed form %.6e\n", s.normal, -knb * A * u);
  EXPECT_NEAR(s.normal, -knb * A * u, 1e-12 * knb * A * u);
  s = {};
  for (int k = 0; k < n; ++k) ParallelBond3::step(c, frame3(0, {0, u / n, u / n}), s);
  std::printf("shear: Fs (%.6e, %.6e), closed form %.6e each\n", s.shear.y, s.shear.z,
              -ksb * A * u);
  EXPECT_NEAR(s.shear.y, -ksb * A * u, 1e-12 * ksb * A * u);
  EXPECT_NEAR(s.shear.z, -ksb * A * u, 1e-12 * ksb * A * u);
  s = {};
  BondStepResult3 r;
  for (int k = 0; k < n; ++k) r = ParallelBond3::step(c, frame3(0, {}, {th / n, 0, 0}), s);
  std::printf("twist: Mt %.6e, closed form %.6e\n", s.twist, -ksb * J * th);
  EXPECT_NEAR(s.twist, -ksb * J * th, 1e-12 * ksb * J * th);
  EXPECT_NEAR(r.force.moment.x, -ksb * J * th, 1e-12 * ksb * J * th);
  s = {};
  for (int k = 0; k < n; ++k) ParallelBond3::step(c, frame3(0, {}, {0, 0, th / n}), s);
  std::printf("bending: Mb %.6e, closed form %.6e\n", s.bend.z, -knb * I * th);
  EXPECT_NEAR(s.bend.z, -knb * I * th, 1e-12 * knb * I * th);
  EXPECT_DOUBLE_EQ(ParallelBond3::rotStiffness(c), ksb * J + knb * I);
  EXPECT_DOUBLE_EQ(ParallelBond3::stiffness(c), (knb + ksb) * A);
  // From a modulus: kn_b = Eb / (Ri + Rj).
  ParallelBond3::Params pm = p;
  pm.normalStiffness = 0;
  pm.modulus = 60e9;
  EXPECT_DOUBLE_EQ(ParallelBond3::derive(pm, kR, 2 * kR).kn, 60e9 / (3 * kR) * A);
}

/// Drives until the bond breaks; returns the value of `watch` at the last intact step.
template <class Drive>
Real loadToBreak(const ParallelBond3::Coeffs& c, BondState3& s, Drive drive, int maxSteps) {
  for (int k = 0; k < maxSteps; ++k) {
    const BondState3 before = s;
    const BondStepResult3 r = ParallelBond3::step(c, drive(), s);
    if (r.broke) {
      EXPECT_EQ(s.status, BondStatus::Broken);
      EXPECT_EQ(length(s.shear) + std::abs(s.normal) + length(s.bend) + std::abs(s.twist), 0);
      s = before;
      return k;
    }
  }
  ADD_FAILURE() << "did not break";
  return -1;
}

TEST(ParallelBond3, BreaksInTensionWithTheBendingTerm) {
  const ParallelBond3::Params p = pbParams();
  const ParallelBond3::Coeffs c = ParallelBond3::derive(p, kR, kR);
  const Real A = kPi * kR * kR, I = kPi * kR * kR * kR * kR / 4, knb = 2e17;
  BondState3 s;
  const Real th = 2e-4;  // bending moment kn I th: 40 MPa at the edge
  ParallelBond3::step(c, frame3(0, {}, {0, th, 0}), s);
  const Real mb = knb * I * th;
  const Real expected = A * (100e6 - mb * kR / I);  // tension at break
  const Real du = 1e-15;
  loadToBreak(
      c, s, [&] { return frame3(-du, {}); }, 10000000);
  const Real tension = -s.normal;
  std::printf("tension at break %.6e N, closed form %.6e N (Mb %.3e N m)\n", tension, expected, mb);
  EXPECT_GT(expected, 0);
  EXPECT_LE(tension, expected);
  EXPECT_GT(tension + knb * A * du, expected);
}

TEST(ParallelBond3, BreaksInShearWithTheTwistTerm) {
  const ParallelBond3::Params p = pbParams();
  const ParallelBond3::Coeffs c = ParallelBond3::derive(p, kR, kR);
  const Real A = kPi * kR * kR, J = kPi * kR * kR * kR * kR / 2, ksb = 1e17;
  BondState3 s;
  const Real th = 3e-4;  // twisting moment ks J th: 30 MPa at the edge
  ParallelBond3::step(c, frame3(0, {}, {th, 0, 0}), s);
  const Real mt = ksb * J * th;
  const Real expected = A * (80e6 - mt * kR / J);
  const Vec3 dir = unit({0, 3, -4});
  const Real du = 1e-15;
  loadToBreak(
      c, s, [&] { return frame3(0, du * dir); }, 10000000);
  std::printf("|Fs| at break %.6e N, closed form %.6e N (Mt %.3e N m)\n", length(s.shear), expected,
              mt);
  EXPECT_LE(length(s.shear), expected);
  EXPECT_GT(length(s.shear) + ksb * A * du, expected);
}

TEST(ParallelBond3, CohesionStrengthRisesWithCompression) {
  ParallelBond3::Params p = pbParams();
  p.shearStrength = 0;
  p.cohesion = 40e6;
  p.frictionAngle = 30 * kDeg;
  const ParallelBond3::Coeffs c = ParallelBond3::derive(p, kR, kR);
  const Real A = kPi * kR * kR, knb = 2e17, ksb = 1e17;
  BondState3 s;
  const Real press = 1e-10;  // closing: Fn = kn A press
  ParallelBond3::step(c, frame3(press, {}), s);
  const Real fn = knb * A * press;
  const Real expected = 40e6 * A + fn * std::tan(30 * kDeg);
  const Real du = 1e-15;
  loadToBreak(
      c, s,
      [&] {
        return frame3(0, {0, 0, du});
      },
      10000000);
  std::printf("cohesion: |Fs| at break %.6e N, closed form c A + Fn tan(phi) = %.6e N\n",
              length(s.shear), expected);
  EXPECT_LE(length(s.shear), expected);
  EXPECT_GT(length(s.shear) + ksb * A * du, expected);
}

// --- Contact bond -------------------------------------------------------

TEST(ContactBond3, BreaksAtItsStrengthsInTensionAndShear) {
  ContactBond3::Params p;
  p.modulus = 3e9;
  p.stiffnessRatio = 2;
  p.tensileStrength = 0.05;
  p.shearStrength = 0.03;
  const ContactBond3::Coeffs c = ContactBond3::derive(p, kR, kR);
  const Real kn = kPi * 3e9 * kR / 2, ks = kn / 2;
  EXPECT_DOUBLE_EQ(c.kn, kn);
  const Real du = 1e-9;
  BondState3 s;
  int k = 0;
  for (; k < 100000; ++k)
    if (ContactBond3::step(c, frame3(-du, {}), s).broke) break;
  std::printf("contact bond: breaks in tension at step %d, closed form %.1f\n", k,
              0.05 / (kn * du));
  EXPECT_EQ(k + 1, static_cast<int>(std::ceil(0.05 / (kn * du))));
  s = {};
  const Vec3 dir = unit({0, 1, 1});
  BondState3 prev;
  for (k = 0; k < 100000; ++k) {
    prev = s;
    if (ContactBond3::step(c, frame3(0, du * dir), s).broke) break;
  }
  std::printf("contact bond: |Fs| before break %.6e N, strength %.6e N\n", length(prev.shear),
              0.03);
  EXPECT_LT(length(prev.shear), 0.03);
  EXPECT_GE(length(prev.shear) + ks * du, 0.03);
}

// --- Softening bond ------------------------------------------------------

SofteningBond3::Params sbParams(Real shearStress) {
  SofteningBond3::Params p;
  p.modulus = 3.3e9;
  p.tensileStress = 50e6;
  p.shearStress = shearStress;
  p.fractureEnergy = 100;
  return p;
}

/// Pulls a bond apart at angle psi from the normal (opening), in-plane shear
/// direction `dir`, and returns the work put in, summed here.
Real workToBreak(const SofteningBond3::Coeffs& c, Real psi, Vec3 dir, BondState3& s) {
  const Real du = c.upMax / 4000;
  FrameForce3 last;
  Real work = 0;
  for (int k = 0; k < 1000000; ++k) {
    const Real dUn = -du * std::cos(psi);
    const Vec3 dUs = du * std::sin(psi) * dir;
    const BondStepResult3 r = SofteningBond3::step(c, frame3(dUn, dUs), s);
    work += 0.5 * ((last.normal + r.force.normal) * dUn - dot(last.shear + r.force.shear, dUs));
    last = r.force;
    if (r.broke) return work;
  }
  ADD_FAILURE() << "did not break";
  return work;
}

TEST(SofteningBond3, WorkToBreakIsGAInPureAndMixedModes) {
  const SofteningBond3::Coeffs c = SofteningBond3::derive(sbParams(50e6), kR, kR);
  const Real A = kPi * kR * kR;  // Rm = R
  EXPECT_DOUBLE_EQ(c.area, A);
  EXPECT_DOUBLE_EQ(c.kn, kPi * 3.3e9 * kR / 2);
  EXPECT_DOUBLE_EQ(c.upMax, 2 * 100 / 50e6);
  ASSERT_TRUE(SofteningBond::softensStably(c));
  for (const Real psiDeg : {0.0, 30.0, 60.0, 90.0}) {
    BondState3 s;
    const Real work = workToBreak(c, psiDeg * kDeg, unit({0, 2, 1}), s);
    std::printf(
        "softening 3D, %2.0f deg from the normal: work %.6e J, G A %.6e J, ratio %.5f, "
        "booked %.6e J\n",
        psiDeg, work, 100 * A, work / (100 * A), s.dissipated);
    EXPECT_NEAR(work, 100 * A, 0.01 * 100 * A);
    EXPECT_NEAR(s.dissipated, work, 1e-5 * work);  // the test's trapezoid at the peak
  }
}

TEST(SofteningBond3, MixedModeWorkFollowsTheInterpolatedStrength) {
  // tau_c = 0.6 sigma_c, Kn = Ks: the return is radial, the force angle is
  // the drive's, and the work is modeStrength(alpha) Up_max / 2.
  const SofteningBond3::Coeffs c = SofteningBond3::derive(sbParams(30e6), kR, kR);
  const Real A = kPi * kR * kR;
  for (const Real psiDeg : {30.0, 60.0}) {
    BondState3 s;
    const Real w = 2 * psiDeg / 180;
    const Real expected = ((1 - w) * 50e6 + w * 30e6) * A * c.upMax / 2;
    const Real work = workToBreak(c, psiDeg * kDeg, {0, 0, 1}, s);
    std::printf("softening 3D, tau_c = 0.6 sigma_c, %2.0f deg: work %.6e J, closed form %.6e J\n",
                psiDeg, work, expected);
    EXPECT_NEAR(work, expected, 0.01 * expected);
  }
}

TEST(SofteningBond3, ShearDirectionTurningInThePlaneLeavesTheMagnitudesAlone) {
  const SofteningBond3::Coeffs c = SofteningBond3::derive(sbParams(50e6), kR, kR);
  const Real du = c.upMax / 2000, psi = 60 * kDeg, spin = 1e-3;  // rad per step about n
  BondState3 fixed, turning;
  Real worst = 0;
  for (int k = 0; k < 100000 && fixed.status != BondStatus::Broken; ++k) {
    const Real dUn = -du * std::cos(psi);
    SofteningBond3::step(c, frame3(dUn, {0, du * std::sin(psi), 0}), fixed);
    // The same motion seen by a frame spinning about n: the drive's
    // direction turns, and the frame's spin carries the stored force along.
    ContactFrame3 f = frame3(dUn, du * std::sin(psi) * rotated({0, 1, 0}, {1, 0, 0}, k * spin));
    setCarry(f, f.n, {spin, 0, 0}, 1);
    SofteningBond3::step(c, f, turning);
    ASSERT_EQ(fixed.status, turning.status) << k;
    if (fixed.status == BondStatus::Broken) break;
    worst = std::max({worst, std::abs(length(turning.shear) - length(fixed.shear)) / c.fsc,
                      std::abs(turning.normal - fixed.normal) / c.fnc,
                      std::abs(turning.plasticDisp - fixed.plasticDisp) / c.upMax});
  }
  std::printf("softening 3D, shear turning 1e-3 rad/step: worst magnitude difference %.3e\n",
              worst);
  EXPECT_EQ(fixed.status, BondStatus::Broken);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(turning.dissipated, fixed.dissipated, 1e-9 * fixed.dissipated);
}

// --- Linear contact ------------------------------------------------------

TEST(LinearSlip3, StiffnessFromAModulus) {
  LinearContactParams p;
  p.modulus = 2.8e9;
  const Real kn = contactNormalStiffness3(p, kR, kR);
  std::printf("Kn equal spheres %.6e N/m, pi Ec R / 2 = %.6e; wall %.6e, pi Ec R = %.6e\n", kn,
              kPi * 2.8e9 * kR / 2, wallContactNormalStiffness3(p, kR), kPi * 2.8e9 * kR);
  EXPECT_DOUBLE_EQ(kn, kPi * 2.8e9 * kR / 2);
  EXPECT_DOUBLE_EQ(wallContactNormalStiffness3(p, kR), kPi * 2.8e9 * kR);
  // Unequal: Rbar = min, L = sum.
  EXPECT_DOUBLE_EQ(contactNormalStiffness3(p, kR, 3 * kR), 2.8e9 * kPi * kR * kR / (4 * kR));
}

TEST(LinearSlip3, CoulombCapAndFrictionWorkAtConstantNormalForce) {
  const Real kn = 1e4, ks = 5e3, mu = 0.4, overlap = 1e-8;
  const Real fn = kn * overlap, cap = mu * fn;
  ContactFrame3 base = frame3(0, {});
  base.overlap = overlap;
  Vec3 shear;
  Real friction = 0, work = 0, slid = 0;
  Vec3 last;
  const Real du = 1e-11;
  // Slide along a direction, then turn the slide by 90 degrees in the plane.
  for (int k = 0; k < 4000; ++k) {
    ContactFrame3 f = base;
    f.dUs = k < 2000 ? du * unit({0, 1, 1}) : du * unit({0, 1, -1});
    const LinearSlipResult3 r = linearSlip3(kn, ks, mu, f, shear);
    EXPECT_LE(length(shear), cap * (1 + 1e-15));
    EXPECT_EQ(r.force.normal, fn);
    friction += r.frictionWork;
    work -= 0.5 * dot(last + r.force.shear, f.dUs);
    last = r.force.shear;
    slid += du;
  }
  const Real energy = 0.5 * lengthSq(shear) / ks;
  std::printf(
      "linear slip 3D: |Fs| %.6e N, cap %.6e N; work %.6e J = strain %.6e + friction "
      "%.6e J\n",
      length(shear), cap, work, energy, friction);
  EXPECT_NEAR(length(shear), cap, 1e-12 * cap);
  EXPECT_NEAR(work, energy + friction, 1e-9 * work);
  // The first leg at the cap: elastic up to cap / ks, then friction mu Fn per slid length.
  EXPECT_EQ(linearStrainEnergy3(kn, ks, overlap, shear), 0.5 * kn * overlap * overlap + energy);
  EXPECT_GT(friction, cap * (slid - 2 * std::sqrt(2.0) * cap / ks) * 0.999);
  // Separation resets the history.
  ContactFrame3 apart = base;
  apart.overlap = -1e-9;
  EXPECT_EQ(linearSlip3(kn, ks, mu, apart, shear).force.normal, 0);
  EXPECT_EQ(shear, Vec3{});
}

TEST(LinearSlip3, FrictionWorkOfAStraightSlideIsMuFnTimesTheSlip) {
  const Real kn = 1e4, ks = 5e3, mu = 0.4, overlap = 1e-8;
  const Real cap = mu * kn * overlap;
  ContactFrame3 f = frame3(0, 1e-11 * unit({0, -2, 1}));
  f.overlap = overlap;
  Vec3 shear;
  Real friction = 0;
  const int n = 3000;
  for (int k = 0; k < n; ++k) friction += linearSlip3(kn, ks, mu, f, shear).frictionWork;
  const Real expected = cap * (n * 1e-11 - cap / ks);  // slid length beyond the elastic part
  std::printf("straight slide: friction work %.6e J, mu Fn (slide - mu Fn / Ks) = %.6e J\n",
              friction, expected);
  EXPECT_NEAR(friction, expected, 1e-3 * expected);
}

}  // namespace
}  // namespace debond
