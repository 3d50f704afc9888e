// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The DCB test (docs/virtual-tests.md section 4) at the coarse radius R = 0.25 mm
// (two rows of discs per arm, 320 discs), the shipped scenario run to its
// 3 mm opening in a few seconds. Checked against physics, not against the
// code's own earlier output: the initial crack is where the bond rule's
// region puts it; the square lattice's modulus in tension is the bond
// modulus; beam theory's formulas give back G by G = P^2/(2b) dC/da; the
// crack grows and its tip only moves forward; the force drops after the
// peak and follows the LEFM propagation branch; the energy ledger closes;
// the elastic branch lies between the rigid-root beam theory and the
// root-rotation correction; the interface forces balance the pull, with
// tension at the tip and compression ahead of it.
#include <gtest/gtest.h>

#include <cmath>

#include "dcb/arm_tension.h"
#include "dcb/dcb_run.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

#ifndef DEBOND_PAPER_SCENARIOS
#error "DEBOND_PAPER_SCENARIOS must point at scenarios/paper"
#endif

namespace debond {
namespace {

const std::string kCoarse = std::string(DEBOND_PAPER_SCENARIOS) + "/dcb-r0.25.toml";

ScenarioDef coarseDef(const std::vector<std::string>& overrides = {}) {
  const ParseResult parsed = parseScenario(kCoarse, overrides);
  EXPECT_TRUE(parsed.scenario.has_value()) << kCoarse;
  return parsed.scenario.value_or(ScenarioDef{});
}

const BondDef& interfaceRule(const ScenarioDef& def) {
  for (const BondDef& b : def.bonds)
    if (b.groupA != b.groupB) return b;
  return def.bonds.front();
}

TEST(DcbSpecimen, InitialCrackLeavesTheFirst20mmUnbonded) {
  const ScenarioDef def = coarseDef();
  BuildResult b = buildWorld(def);
  ASSERT_TRUE(b.errors.empty()) << b.errors.front();
  const DcbGeometry g = dcbGeometry(b.world, b.loading);
  ASSERT_TRUE(g.errors.empty()) << g.errors.front();
  // One interface bond per column of the square lattice beyond x = 20 mm.
  const Real spacing = 2 * def.specimen.radius;
  EXPECT_EQ(g.interfaceBonds, std::size_t(std::lround(20e-3 / spacing)));
  for (const InterfaceBondSample& s : dcbInterface(b.world, g)) EXPECT_GT(s.x, 20e-3);
  EXPECT_NEAR(g.initialTip, 20e-3 + def.specimen.radius, 1e-9);
  EXPECT_NEAR(g.loadLine, def.specimen.radius, 1e-9);
  EXPECT_NEAR(g.armThickness, 1e-3, 1e-9);
}

TEST(DcbBeamTheory, PropagationBranchReleasesG) {
  DcbBeamTheory t;
  t.modulus = 60e9;
  t.width = 1;
  t.armThickness = 1e-3;
  t.fractureEnergy = 100;
  for (Real a : {0.02, 0.025, 0.032}) {
    // G = P^2 / (2 b) dC/da by central differences, at the critical force.
    const Real h = 1e-7;
    const Real dC = (t.compliance(a + h) - t.compliance(a - h)) / (2 * h);
    const Real P = t.criticalForce(a);
    EXPECT_NEAR(P * P / (2 * t.width) * dC, t.fractureEnergy, 1e-6 * t.fractureEnergy);
    const Real dCc = (t.correctedCompliance(a + h) - t.correctedCompliance(a - h)) / (2 * h);
    const Real Pc = t.correctedCriticalForce(a);
    EXPECT_NEAR(Pc * Pc / (2 * t.width) * dCc, t.fractureEnergy, 1e-6 * t.fractureEnergy);
    EXPECT_NEAR(t.propagationForce(t.criticalOpening(a)), P, 1e-9 * P);
    EXPECT_NEAR(t.propagationCrackLength(t.criticalOpening(a)), a, 1e-9 * a);
    EXPECT_GT(t.correctedCompliance(a), t.compliance(a));
  }
}

TEST(DcbArm, TensionModulusOfTheSquareLatticeIsTheBondModulus) {
  // Along a row of a square lattice only the parallel bonds carry tension
  // (the linear contacts open): each bond kn_b A = E_b t for a row 2R high
  // and 2R long, so E = E_b.
  const ScenarioDef def = coarseDef();
  const ArmTensionResult arm = measureArmModulus(def, "upper");
  ASSERT_TRUE(arm.ok()) << arm.errors.front();
  const Real eb = std::get<ParallelBond::Params>(def.bonds.front().params).modulus;
  EXPECT_NEAR(arm.modulus, eb, 0.01 * eb);
  EXPECT_NEAR(arm.gripModulus, arm.modulus, 0.01 * arm.modulus);
  EXPECT_NEAR(arm.armThickness, 1e-3, 1e-9);
  EXPECT_LT(arm.kineticOverStrain, 1e-3);
}

/// The coarse DCB, run once for the tests below.
class DcbCoarse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Twice the shipped opening rate (1 m/s instead of 0.5 m/s), to keep the
    // run to a few seconds; still quasi-static once the crack runs.
    def_ = new ScenarioDef(
        coarseDef({"boundary[0].velocity=[0, 0.5]", "boundary[1].velocity=[0, -0.5]"}));
    BuildResult b = buildWorld(*def_);
    ASSERT_TRUE(b.errors.empty()) << b.errors.front();
    arm_ = new ArmTensionResult(measureArmModulus(*def_, "upper"));
    DcbOptions o;
    o.targetOpening = 2 * def_->stop.displacement;  // the loading displacement is half the opening
    o.profileOpenings = {1e-3, 2e-3, o.targetOpening};
    o.peakFrom = 0.5e-3;
    o.rampTime = 0.5e-3;
    run_ = new DcbResult(runDcb(b.world, b.loading, o));
    theory_ = new DcbBeamTheory;
    theory_->modulus = arm_->modulus;
    theory_->width = def_->thickness;
    theory_->armThickness = run_->geometry.armThickness;
    const auto& q = std::get<SofteningBond::Params>(interfaceRule(*def_).params);
    theory_->fractureEnergy = q.fractureEnergy;
    theory_->foundationModulus = q.modulus;
    comparison_ = new DcbComparison(compareWithBeamTheory(*run_, *theory_, 0.5e-3, 1e-3));
  }
  static void TearDownTestSuite() {
    delete def_;
    delete arm_;
    delete run_;
    delete theory_;
    delete comparison_;
  }
  static ScenarioDef* def_;
  static ArmTensionResult* arm_;
  static DcbResult* run_;
  static DcbBeamTheory* theory_;
  static DcbComparison* comparison_;
};

ScenarioDef* DcbCoarse::def_ = nullptr;
ArmTensionResult* DcbCoarse::arm_ = nullptr;
DcbResult* DcbCoarse::run_ = nullptr;
DcbBeamTheory* DcbCoarse::theory_ = nullptr;
DcbComparison* DcbCoarse::comparison_ = nullptr;

TEST_F(DcbCoarse, RunsToTheTargetOpening) {
  ASSERT_TRUE(arm_->ok());
  ASSERT_TRUE(run_->ok()) << run_->status;
  EXPECT_GE(run_->samples.back().opening, 3e-3);
  EXPECT_EQ(run_->profiles.size(), 3u);
}

TEST_F(DcbCoarse, CrackTipOnlyAdvancesAndGrowsAsBeamTheorySays) {
  const auto& S = run_->samples;
  for (std::size_t k = 1; k < S.size(); ++k) EXPECT_GE(S[k].crackTip, S[k - 1].crackTip) << k;
  const Real a0 = comparison_->initialCrack;
  EXPECT_NEAR(a0, 20e-3, 1e-9);
  // LEFM: at 3 mm the crack has grown from 20 mm to about 31.7 mm.
  const Real expected = theory_->propagationCrackLength(S.back().opening);
  EXPECT_GT(expected, a0 + 10e-3);
  EXPECT_NEAR(comparison_->finalCrackLength, expected, 0.05 * expected);
  EXPECT_EQ(S.back().interface[2] + S.back().interface[1] + S.back().interface[0],
            run_->geometry.interfaceBonds);
}

TEST_F(DcbCoarse, ForceDropsAfterThePeakAlongThePropagationBranch) {
  const auto& S = run_->samples;
  // The peak comes once the crack starts, not at the end.
  EXPECT_LT(run_->peakOpening, 0.7 * S.back().opening);
  Real late = 0;
  int n = 0;
  for (const auto& s : S)
    if (s.opening > 0.9 * S.back().opening) late += s.force, ++n;
  ASSERT_GT(n, 0);
  late /= n;
  EXPECT_LT(late, 0.8 * comparison_->quasiStaticPeakForce);
  // Target (b): the propagation branch within 10 % of P = sqrt(G b E I) / a.
  EXPECT_GT(comparison_->propagationSamples, 100);
  EXPECT_LT(std::abs(comparison_->propagationMeanError), 0.10);
  // Energy dissipated in the crack per unit of new crack area is G.
  EXPECT_NEAR(comparison_->dissipatedPerArea, theory_->fractureEnergy,
              0.05 * theory_->fractureEnergy);
}

TEST_F(DcbCoarse, EnergyBalanceCloses) {
  for (const auto& s : run_->samples) {
    if (s.opening < 0.5e-3) continue;
    EXPECT_LT(std::abs(s.imbalance), 0.01 * s.input) << "at opening " << s.opening;
  }
  const DcbSample& end = run_->samples.back();
  EXPECT_GT(end.input, 0);
  EXPECT_GT(end.softening, 0);
  EXPECT_LT(comparison_->endImbalanceOverInput, 0.01);
}

TEST_F(DcbCoarse, ElasticBranchLiesBetweenRigidRootAndRootRotationBeamTheory) {
  // Before the crack grows the opening is C P. Simple beam theory, the arms
  // built in at the tip, is the stiffest the specimen can be; the interface
  // and the uncracked arms ahead of the tip let the root rotate, which
  // Kanninen's foundation model puts at +3/(lambda a), about 10 % here.
  const DcbComparison& c = *comparison_;
  ASSERT_GT(c.elasticSamples, 20);
  EXPECT_GT(c.compliance, 0.99 * c.complianceSimple);
  EXPECT_LT(c.compliance, 1.02 * c.complianceCorrected);
  // The issue asks for 5 % of 2 a^3 / (3 E I): met at this radius (the finer
  // radii sit near the root-rotation value, docs/dcb-results.md).
  EXPECT_NEAR(c.compliance / c.complianceSimple, 1, 0.05);
  EXPECT_LT(std::abs(c.fitIntercept), 0.05 * c.peakSimple);
}

TEST_F(DcbCoarse, InterfaceForcesBalanceThePullWithTensionAtTheTip) {
  for (const DcbProfile& p : run_->profiles) {
    const bool elastic = p.crackTip == run_->geometry.initialTip;
    Real tensionSum = 0, peak = 0, peakX = 0, mostCompression = 0, compressionX = 0;
    for (const InterfaceBondSample& b : p.bonds) {
      const Real tension = -b.normalForce;
      tensionSum += tension;
      if (tension > peak) peak = tension, peakX = b.x;
      if (-tension > mostCompression) mostCompression = -tension, compressionX = b.x;
    }
    // The upper arm's vertical equilibrium: the pull is carried by the
    // interface (the held right end is far from the tip). Checked before the
    // crack runs: at this resolution it advances by bursts that set the arms
    // ringing, and an instantaneous balance then includes their inertia.
    if (elastic) {
      EXPECT_NEAR(tensionSum, p.force, 0.05 * p.force) << "opening " << p.opening;
    }
    // Fig. 9: tension peaks within a bond or two of the tip, compression
    // follows a few millimetres ahead.
    EXPECT_LT(peakX - p.crackTip, 2.5 * 2 * def_->specimen.radius) << "opening " << p.opening;
    EXPECT_GT(mostCompression, 0.1 * peak) << "opening " << p.opening;
    EXPECT_GT(compressionX - p.crackTip, 0.2e-3);
    EXPECT_LT(compressionX - p.crackTip, 5e-3);
  }
}

}  // namespace
}  // namespace debond
