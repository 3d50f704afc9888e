// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Single bonds driven through prescribed displacement increments (docs/models.md
// section 4). Every check is against a closed form written out here, never
// against the law's own output: the elastic slopes, the strengths, the
// bilinear softening line and its area G A, the permanent opening left by
// unloading, and the stresses at which a parallel bond breaks. The work a
// test puts in is summed here independently (trapezoidal rule on the returned
// forces), so energy checks do not trust the law's bookkeeping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "laws/law_table.h"

namespace debond {
namespace {

constexpr Real kR = 1e-6;  // disc radius (m)
constexpr Real kT = 1;     // thickness (m)
constexpr Real kDeg = kPi / 180;

/// A contact frame along x with the given increments (closing dUn > 0).
ContactFrame frame(Real dUn, Real dUs, Real dTheta = 0) {
  ContactFrame f{};
  f.n = {1, 0};
  f.s = {0, 1};
  f.distance = 2 * kR;
  f.overlap = 0;
  f.dUn = dUn;
  f.dUs = dUs;
  f.dTheta = dTheta;
  return f;
}

/// Drives one bond and sums the work put into it, independently of the law:
/// W += (F0 + F1)/2 . (dUn, -dUs, -dTheta), the trapezoidal rule on the
/// forces the law returns (Fn > 0 compressive does work Fn dUn when closing).
template <class M>
struct BondDriver {
  typename M::Coeffs c;
  BondState s;
  FrameForce last;
  Real closing = 0;  // sum of dUn (m)
  Real slip = 0;     // sum of dUs (m)
  Real turn = 0;     // sum of dTheta (rad)
  Real work = 0;     // J

  explicit BondDriver(const typename M::Params& p) : c(M::derive(p, kR, kR, kT)) {}

  BondStepResult move(Real dUn, Real dUs, Real dTheta = 0) {
    const BondStepResult r = M::step(c, frame(dUn, dUs, dTheta), s);
    work += 0.5 * ((last.normal + r.force.normal) * dUn - (last.shear + r.force.shear) * dUs -
                   (last.moment + r.force.moment) * dTheta);
    last = r.force;
    closing += dUn;
    slip += dUs;
    turn += dTheta;
    return r;
  }
  Real opening() const { return -closing; }
  Real tension() const { return -last.normal; }
  bool isBroken() const { return s.status == BondStatus::Broken; }
};

// ---------------------------------------------------------------- softening

// Interface of Table 1: Ec = 3.3 GPa, 50 MPa, G = 100 J/m^2. Equal discs of
// 1 um: Kn = Ec t, A = 2 R t = 2e-6 m^2, Fnc = 100 N, Up_max = 2G/sigma = 4 um.
constexpr Real kEc = 3.3e9;
constexpr Real kSigma = 50e6;
constexpr Real kG = 100;
constexpr Real kArea = 2 * kR * kT;
constexpr Real kUpMax = 2 * kG / kSigma;

SofteningBond::Params interface(Real kratio = 1, Real tau = kSigma) {
  return {.modulus = kEc,
          .stiffnessRatio = kratio,
          .tensileStress = kSigma,
          .shearStress = tau,
          .fractureEnergy = kG};
}

/// Strength of Eq. 12 at angle alpha, unsoftened.
Real mixedStrength(Real fnc, Real fsc, Real alpha) {
  return (1 - 2 * alpha / kPi) * fnc + (2 * alpha / kPi) * fsc;
}

/// Softening line in force-displacement space for one mode with stiffness k,
/// strength fc: u = Up + F/k and F = fc (1 - Up/Up_max) give
/// F = fc (1 - u/Up_max) / (1 - fc/(k Up_max)), zero at u = Up_max.
Real softeningLine(Real fc, Real k, Real u) {
  return fc * (1 - u / kUpMax) / (1 - fc / (k * kUpMax));
}

TEST(SofteningBond, DerivesStiffnessStrengthAndUpMaxFromModuliAndStresses) {
  const auto c = SofteningBond::derive(interface(2.5), 1e-6, 2e-6, kT);
  EXPECT_DOUBLE_EQ(c.kn, kEc * 2 * 1e-6 * kT / 3e-6);  // Ec 2 min(R) t / (Ri + Rj)
  EXPECT_DOUBLE_EQ(c.ks, c.kn / 2.5);
  EXPECT_DOUBLE_EQ(c.area, 2 * 1.5e-6 * kT);  // A = 2 Rm t, Eqs. 10-11
  EXPECT_DOUBLE_EQ(c.fnc, kSigma * c.area);
  EXPECT_DOUBLE_EQ(c.upMax, kUpMax);  // Eq. 9
  EXPECT_TRUE(SofteningBond::softensStably(c));
  EXPECT_TRUE(interface().validate().empty());
  SofteningBond::Params twice = interface();
  twice.tensileStrength = 100;  // both a force and a stress
  EXPECT_EQ(twice.validate().size(), 1u);
  EXPECT_EQ(SofteningBond::Params{}.validate().size(), 4u);
}

TEST(SofteningBond, PureTensionIsBilinearAndDissipatesGTimesArea) {
  BondDriver<SofteningBond> d(interface());
  const Real kn = kEc * kT, fnc = kSigma * kArea, du = kUpMax / 10000;
  ASSERT_DOUBLE_EQ(d.c.kn, kn);
  ASSERT_DOUBLE_EQ(d.c.fnc, fnc);
  Real peak = 0, energyGap = 0;
  int yieldCount = 0, breakCount = 0;
  for (int i = 0; i < 20000 && !d.isBroken(); ++i) {
    const BondStepResult r = d.move(-du, 0);
    yieldCount += r.yielded;
    breakCount += r.broke;
    if (d.isBroken()) break;
    peak = std::max(peak, d.tension());
    EXPECT_EQ(d.last.shear, 0);
    if (d.s.status == BondStatus::Intact) {
      EXPECT_NEAR(d.tension(), kn * d.opening(), 1e-9 * fnc);  // slope Kn
    } else {
      EXPECT_NEAR(d.tension(), softeningLine(fnc, kn, d.opening()), 1e-6 * fnc);
      EXPECT_NEAR(d.s.plasticDisp, d.opening() - d.tension() / kn, 1e-9 * kUpMax);
    }
    const Real stored = SofteningBond::strainEnergy(d.c, d.s);
    energyGap = std::max(energyGap, std::abs(d.work - stored - d.s.dissipated));
  }
  ASSERT_TRUE(d.isBroken());
  EXPECT_EQ(yieldCount, 1);
  EXPECT_EQ(breakCount, 1);
  EXPECT_NEAR(peak, fnc, 1e-3 * fnc);
  EXPECT_LE(peak, fnc * (1 + 1e-12));
  EXPECT_NEAR(d.opening(), kUpMax, 1.01 * du);  // the line reaches zero at Up_max
  const Real ga = kG * kArea;
  EXPECT_NEAR(d.work, ga, 0.01 * ga);
  EXPECT_NEAR(d.s.dissipated, ga, 0.01 * ga);
  EXPECT_LT(energyGap, 1e-4 * ga);  // work = strain energy + dissipated, every step
}

TEST(SofteningBond, UnloadsWithInitialStiffnessLeavingPermanentOpening) {
  BondDriver<SofteningBond> d(interface());
  const Real kn = kEc * kT, fnc = kSigma * kArea, du = kUpMax / 10000;
  while (d.opening() < 0.5 * kUpMax) d.move(-du, 0);
  ASSERT_EQ(d.s.status, BondStatus::Yielded);
  const Real up = d.s.plasticDisp, u1 = d.opening(), t1 = d.tension();
  const Real softened = fnc * (1 - up / kUpMax);
  EXPECT_NEAR(t1, softened, 1e-6 * fnc);
  const Real dissipated = d.s.dissipated;
  // Unload: slope Kn, no further plasticity, down to zero force at Up.
  const Real permanent = u1 - t1 / kn;
  while (d.opening() > permanent - 0.1 * up) {
    const Real before = d.tension();
    d.move(du / 10, 0);
    EXPECT_NEAR(before - d.tension(), kn * du / 10, 1e-6 * kn * du);  // slope Kn
    EXPECT_NEAR(d.last.normal, kn * (d.closing + permanent), 1e-9 * fnc);
  }
  EXPECT_NEAR(permanent, up, 1e-9 * kUpMax);  // the permanent opening is Up
  EXPECT_GT(d.last.normal, 0);                // closed past it: elastic compression
  EXPECT_EQ(d.s.plasticDisp, up);
  EXPECT_EQ(d.s.dissipated, dissipated);
  // Reload: elastic again up to the softened strength, not the original one.
  Real peak = 0;
  while (d.s.plasticDisp == up) {
    d.move(-du / 10, 0);
    peak = std::max(peak, d.tension());
  }
  EXPECT_NEAR(peak, softened, 1e-3 * softened);
  EXPECT_LT(peak, 0.6 * fnc);
  EXPECT_NEAR(d.opening(), u1, 0.2 * du);  // back on the same softening line
}

/// Pure shear through the shear spring Ks = Kn / kratio with strength tau A.
void checkPureShear(Real kratio, Real tau) {
  SCOPED_TRACE("kratio " + std::to_string(kratio) + ", tau " + std::to_string(tau));
  BondDriver<SofteningBond> d(interface(kratio, tau));
  const Real ks = kEc * kT / kratio, fsc = tau * kArea, du = kUpMax / 10000;
  ASSERT_DOUBLE_EQ(d.c.ks, ks);
  Real peak = 0;
  for (int i = 0; i < 20000 && !d.isBroken(); ++i) {
    d.move(0, du);
    if (d.isBroken()) break;
    const Real shear = std::abs(d.last.shear);
    peak = std::max(peak, shear);
    EXPECT_EQ(d.last.normal, 0);
    if (d.s.status == BondStatus::Intact)
      EXPECT_NEAR(shear, ks * d.slip, 1e-9 * fsc);
    else
      EXPECT_NEAR(shear, softeningLine(fsc, ks, d.slip), 1e-6 * fsc);
  }
  ASSERT_TRUE(d.isBroken());
  EXPECT_NEAR(peak, fsc, 1e-3 * fsc);
  EXPECT_NEAR(d.slip, kUpMax, 1.01 * du);
  const Real gIIA = 0.5 * fsc * kUpMax;  // Eq. 9 with the shared Up_max
  EXPECT_NEAR(d.work, gIIA, 0.01 * gIIA);
  EXPECT_NEAR(d.s.dissipated, gIIA, 0.01 * gIIA);
}

TEST(SofteningBond, PureShearIsBilinearAndDissipatesGTimesArea) {
  checkPureShear(1, kSigma);    // Ks = Kn: G_II A = G A
  checkPureShear(2.5, kSigma);  // Ks != Kn, same energy
  checkPureShear(2.5, 80e6);    // tau_c != sigma_c: G_II = tau_c Up_max / 2
}

/// Mixed mode at force angle alpha with Kn = Ks: proportional loading keeps
/// the force direction, so the plastic displacement is a straight line at
/// alpha and the softening is radial.
void checkMixedMode(Real alpha) {
  SCOPED_TRACE("alpha " + std::to_string(alpha / kDeg) + " deg");
  BondDriver<SofteningBond> d(interface(1, 80e6));
  const Real k = kEc * kT, fnc = kSigma * kArea, fsc = 80e6 * kArea, du = kUpMax / 10000;
  const Real fmax = mixedStrength(fnc, fsc, alpha);
  Real peak = 0;
  for (int i = 0; i < 20000 && !d.isBroken(); ++i) {
    d.move(-du * std::cos(alpha), du * std::sin(alpha));
    if (d.isBroken()) break;
    const Real t = d.tension(), sh = std::abs(d.last.shear), f = std::hypot(t, sh);
    peak = std::max(peak, f);
    EXPECT_NEAR(std::atan2(sh, t), alpha, 1e-9);  // the force direction stays fixed
    if (d.s.status == BondStatus::Yielded) {
      const Real upN = d.opening() - t / k, upS = d.slip - sh / k;
      EXPECT_NEAR(std::atan2(upS, upN), alpha, 1e-6);  // dUp parallel to the force
      EXPECT_NEAR(std::hypot(upN, upS), d.s.plasticDisp, 1e-9 * kUpMax);
      EXPECT_NEAR(f, fmax * (1 - d.s.plasticDisp / kUpMax), 1e-9 * fmax);
    }
  }
  ASSERT_TRUE(d.isBroken());
  EXPECT_NEAR(peak, fmax, 1e-3 * fmax);
  EXPECT_NEAR(d.s.dissipated, 0.5 * fmax * kUpMax, 0.01 * 0.5 * fmax * kUpMax);
  EXPECT_NEAR(d.work, 0.5 * fmax * kUpMax, 0.01 * 0.5 * fmax * kUpMax);
}

TEST(SofteningBond, MixedModeYieldsAtAngleInterpolatedStrength) {
  checkMixedMode(30 * kDeg);
  checkMixedMode(60 * kDeg);
}

TEST(SofteningBond, MixedModeWithUnequalStiffnessFlowsAlongTheForce) {
  const Real kratio = 2.5;
  BondDriver<SofteningBond> d(interface(kratio, 80e6));
  const Real kn = kEc * kT, ks = kn / kratio, fnc = kSigma * kArea, fsc = 80e6 * kArea;
  const Real alpha = 30 * kDeg, du = kUpMax / 10000;
  // Elastic force angle alpha: tan(alpha) = Ks us / (Kn un).
  const Real theta = std::atan(std::tan(alpha) * kn / ks);
  Real peak = 0, upN = 0, upS = 0, energyGap = 0;
  int plasticSteps = 0;
  for (int i = 0; i < 40000 && !d.isBroken(); ++i) {
    const Real up = d.s.plasticDisp;
    d.move(-du * std::cos(theta), du * std::sin(theta));
    if (d.isBroken()) break;
    const Real t = d.tension(), sh = std::abs(d.last.shear), f = std::hypot(t, sh);
    if (d.s.status == BondStatus::Intact) {
      EXPECT_NEAR(std::atan2(sh, t), alpha, 1e-9);
      peak = std::max(peak, f);
      continue;
    }
    // Plastic displacement seen from outside: total minus elastic, per mode.
    const Real nextN = d.opening() - t / kn, nextS = d.slip - sh / ks;
    const Real dN = nextN - upN, dS = nextS - upS, dUp = std::hypot(dN, dS);
    upN = nextN;
    upS = nextS;
    if (up == 0) peak = std::max(peak, f);  // the yield step still counts
    ++plasticSteps;
    EXPECT_NEAR(dUp, d.s.plasticDisp - up, 1e-6 * dUp + 1e-18);
    EXPECT_NEAR(dN * sh - dS * t, 0, 1e-6 * dUp * f);  // increment parallel to the force
    const Real a = std::atan2(sh, t);
    EXPECT_NEAR(f, mixedStrength(fnc, fsc, a) * (1 - d.s.plasticDisp / kUpMax), 1e-9 * fsc);
    energyGap = std::max(energyGap,
                         std::abs(d.work - SofteningBond::strainEnergy(d.c, d.s) - d.s.dissipated));
  }
  ASSERT_TRUE(d.isBroken());
  EXPECT_GT(plasticSteps, 1000);
  EXPECT_NEAR(peak, mixedStrength(fnc, fsc, alpha), 1e-3 * fnc);
  EXPECT_LT(energyGap, 1e-3 * fnc * kUpMax);
}

TEST(SofteningBond, CompressionNeverYields) {
  BondDriver<SofteningBond> d(interface());
  const Real kn = kEc * kT, fnc = kSigma * kArea, fsc = fnc;
  const Real du = 10 * fnc / kn / 1000;
  for (int i = 0; i < 1000; ++i) d.move(du, 0);  // ten times the tensile strength
  EXPECT_EQ(d.s.status, BondStatus::Intact);
  EXPECT_NEAR(d.last.normal, kn * d.closing, 1e-9 * fnc);
  EXPECT_EQ(d.s.dissipated, 0);
  // Shear under that compression yields at Fsc (not raised by the pressure),
  // and the compressive normal force stays elastic.
  const Real normal = d.last.normal, ds = fsc / d.c.ks / 1000;
  Real peak = 0;
  while (d.s.status == BondStatus::Intact) {
    d.move(0, ds);
    peak = std::max(peak, std::abs(d.last.shear));
  }
  EXPECT_NEAR(peak, fsc, 1e-3 * fsc);
  EXPECT_EQ(d.last.normal, normal);
}

TEST(SofteningBond, BrokenBondCarriesNothingAndStaysBroken) {
  BondDriver<SofteningBond> d(interface());
  const Real du = kUpMax / 1000;
  while (!d.isBroken()) d.move(-du, 0);
  const Real dissipated = d.s.dissipated;
  const std::pair<Real, Real> moves[] = {{du, 0}, {1e-3, 1e-3}, {-1e-3, -1e-3}};
  for (const auto& [dn, ds] : moves) {
    const BondStepResult r = d.move(dn, ds, 0.1);
    EXPECT_EQ(r.force.normal, 0);
    EXPECT_EQ(r.force.shear, 0);
    EXPECT_EQ(r.force.moment, 0);
    EXPECT_FALSE(r.broke);
    EXPECT_EQ(r.dissipated, 0);
  }
  EXPECT_TRUE(d.isBroken());
  EXPECT_EQ(SofteningBond::strainEnergy(d.c, d.s), 0);
  EXPECT_EQ(d.s.dissipated, dissipated);
}

// ----------------------------------------------------------------- parallel

// Glass fibre: Eb = 60 GPa on equal 1 um discs, kn_b = Eb / (2R) = 3e16 Pa/m,
// Rb = R, A = 2e-6 m^2, J = (2/3) R^3 t; 50 MPa in tension and shear.
constexpr Real kEb = 60e9;
constexpr Real kKnb = kEb / (2 * kR);
constexpr Real kJ = (2.0 / 3.0) * kR * kR * kR * kT;

ParallelBond::Params fibre() {
  return {
      .modulus = kEb, .stiffnessRatio = 2.5, .tensileStrength = kSigma, .shearStrength = kSigma};
}

TEST(ParallelBond, StiffnessesAreKnbTimesAreaAndKnbTimesInertia) {
  BondDriver<ParallelBond> d(fibre());
  const Real knb = kKnb, ksb = kKnb / 2.5;
  EXPECT_FALSE(ParallelBond::kReplacesContact);
  EXPECT_DOUBLE_EQ(ParallelBond::stiffness(d.c), (knb + ksb) * kArea);
  EXPECT_DOUBLE_EQ(ParallelBond::rotStiffness(d.c), knb * kJ);
  const Real un = 1e-10, us = 2e-10, th = 1e-5;
  for (int i = 0; i < 10; ++i) d.move(-un / 10, us / 10, th / 10);
  EXPECT_NEAR(d.tension(), knb * kArea * un, 1e-9 * knb * kArea * un);
  EXPECT_NEAR(d.last.shear, -ksb * kArea * us, 1e-9 * ksb * kArea * us);
  EXPECT_NEAR(d.last.moment, -knb * kJ * th, 1e-9 * knb * kJ * th);
  EXPECT_NEAR(d.work, ParallelBond::strainEnergy(d.c, d.s), 1e-9 * d.work);
}

TEST(ParallelBond, BreaksAtTensileStrength) {
  BondDriver<ParallelBond> d(fibre());
  const Real du = kSigma / kKnb / 2000;
  Real stress = 0;
  while (!d.isBroken()) {
    d.move(-du, 0);
    if (!d.isBroken()) stress = d.tension() / kArea;
  }
  EXPECT_NEAR(stress, kSigma, 1e-3 * kSigma);
  EXPECT_LT(stress, kSigma);
  EXPECT_EQ(d.last.normal, 0);
  EXPECT_NEAR(d.s.dissipated, 0.5 * kSigma * kArea * kSigma / kKnb, 2e-3 * d.s.dissipated);
}

TEST(ParallelBond, BendingMomentBringsTheTensileBreakForward) {
  BondDriver<ParallelBond> d(fibre());
  // A rotation whose moment gives |M| Rb / J = 20 MPa at the periphery.
  const Real bending = 20e6, theta = bending / (kKnb * kR);
  d.move(0, 0, theta);
  ASSERT_FALSE(d.isBroken());
  EXPECT_NEAR(std::abs(d.last.moment) * kR / kJ, bending, 1e-9 * bending);
  const Real du = kSigma / kKnb / 2000;
  Real stress = 0;
  while (!d.isBroken()) {
    d.move(-du, 0);
    if (!d.isBroken()) stress = d.tension() / kArea;
  }
  EXPECT_NEAR(stress, kSigma - bending, 1e-3 * kSigma);  // sigma = T/A + |M| Rb / J
  // Pure bending breaks when |M| Rb / J reaches sigma_c.
  BondDriver<ParallelBond> b(fibre());
  Real moment = 0;
  while (!b.isBroken()) {
    b.move(0, 0, -theta / 1000);
    if (!b.isBroken()) moment = b.last.moment;
  }
  EXPECT_NEAR(moment * kR / kJ, kSigma, 1e-3 * kSigma);
}

TEST(ParallelBond, BreaksAtShearStrength) {
  BondDriver<ParallelBond> d(fibre());
  const Real du = kSigma / (kKnb / 2.5) / 2000;
  Real stress = 0;
  while (!d.isBroken()) {
    d.move(0, du);
    if (!d.isBroken()) stress = std::abs(d.last.shear) / kArea;
  }
  EXPECT_NEAR(stress, kSigma, 1e-3 * kSigma);
}

TEST(ParallelBond, CohesiveShearStrengthGrowsWithCompression) {
  ParallelBond::Params p = fibre();
  p.shearStrength = 0;
  p.cohesion = 40e6;
  p.frictionAngle = 30 * kDeg;
  EXPECT_TRUE(p.validate().empty());
  BondDriver<ParallelBond> d(p);
  const Real pressure = 10e6;  // sigma_n = -10 MPa
  d.move(pressure / kKnb, 0);
  const Real du = 50e6 / (kKnb / 2.5) / 2000;
  Real stress = 0;
  while (!d.isBroken()) {
    d.move(0, du);
    if (!d.isBroken()) stress = std::abs(d.last.shear) / kArea;
  }
  const Real expected = 40e6 + pressure * std::tan(30 * kDeg);  // c - sigma_n tan(phi)
  EXPECT_NEAR(stress, expected, 1e-3 * expected);
}

// ------------------------------------------------------------------ contact

ContactBond::Params pointBond() {
  return {.normalStiffness = 1e9, .stiffnessRatio = 2, .tensileStrength = 100, .shearStrength = 80};
}

TEST(ContactBond, HoldsTensionUpToItsStrengthThenBreaks) {
  BondDriver<ContactBond> d(pointBond());
  const Real kn = 1e9, fnc = 100, du = fnc / kn / 2000;
  Real held = 0;
  while (!d.isBroken()) {
    d.move(-du, 0);
    if (d.isBroken()) break;
    EXPECT_NEAR(d.tension(), kn * d.opening(), 1e-9 * fnc);
    held = d.tension();
  }
  EXPECT_NEAR(held, fnc, 1e-3 * fnc);
  EXPECT_LT(held, fnc);
  EXPECT_EQ(d.move(-du, 0).force.normal, 0);
  EXPECT_TRUE(d.isBroken());
}

TEST(ContactBond, BreaksInShearAtShearStrength) {
  BondDriver<ContactBond> d(pointBond());
  const Real ks = 0.5e9, fsc = 80, du = fsc / ks / 2000;
  Real held = 0;
  while (!d.isBroken()) {
    d.move(0, -du);
    if (!d.isBroken()) held = d.last.shear;
  }
  EXPECT_NEAR(held, fsc, 1e-3 * fsc);
  EXPECT_NEAR(d.work, d.s.dissipated, 1e-9 * d.work);
}

TEST(ContactBond, CarriesCompressionWithoutBreaking) {
  BondDriver<ContactBond> d(pointBond());
  for (int i = 0; i < 1000; ++i) d.move(1e-9, 0);  // 10 times Fnc in compression
  EXPECT_FALSE(d.isBroken());
  EXPECT_NEAR(d.last.normal, 1e9 * 1e-6, 1e-6);
  const auto c = ContactBond::derive({.modulus = 3e9, .tensileStrength = 1, .shearStrength = 1},
                                     1e-6, 3e-6, kT);
  EXPECT_DOUBLE_EQ(c.kn, 3e9 * 2 * 1e-6 * kT / 4e-6);     // Ec 2 min(R) t / (Ri + Rj)
  EXPECT_DOUBLE_EQ(ContactBond::stiffness(c), 2 * c.kn);  // Ks = Kn / 1
}

// ---------------------------------------------------------------- law table

TEST(LawTable, ListsEveryBondModelOnceByName) {
  std::vector<std::string> names;
  forEachBondModel([&](auto tag) { names.emplace_back(decltype(tag)::Model::kName); });
  EXPECT_EQ(names, (std::vector<std::string>{"contact_bond", "parallel_bond", "softening_bond"}));
  EXPECT_EQ(names.size(), kBondModelCount);
  bool replaces = true;
  EXPECT_TRUE(visitBondModel("parallel_bond",
                             [&](auto tag) { replaces = decltype(tag)::Model::kReplacesContact; }));
  EXPECT_FALSE(replaces);
  EXPECT_FALSE(visitBondModel("no_such_bond", [](auto) {}));
}

}  // namespace
}  // namespace debond
