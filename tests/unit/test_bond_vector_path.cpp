// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The bond stage's two paths give the same bits: the elastic step of a run
// of bonds in vector lanes (elasticPass) against the scalar law step(), lane
// by lane, on random bonds of which some break, some yield and some are
// already broken; and the whole stage (forces, moments, records, states,
// dissipated work) with each path on a bonded strip whose weakest bonds
// break within the step.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <tuple>

#include "bonds/bond_stage.h"
#include "bonds/bond_store.h"
#include "laws/contact_bond.h"
#include "laws/parallel_bond.h"
#include "laws/softening_bond.h"
#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

constexpr std::size_t kRun = 64;

ParallelBond::Params parallelParams() {
  ParallelBond::Params p;
  p.modulus = 7e10;
  p.stiffnessRatio = 2.5;
  p.tensileStrength = 1e9;
  p.cohesion = 5e8;
  p.frictionAngle = 0.5;
  return p;
}
SofteningBond::Params softeningParams() {
  SofteningBond::Params p;
  p.modulus = 3e9;
  p.stiffnessRatio = 2.5;
  p.tensileStress = 8e7;
  p.shearStress = 1e8;
  p.fractureEnergy = 100;
  return p;
}
ContactBond::Params contactParams() {
  ContactBond::Params p;
  p.modulus = 3e9;
  p.tensileStrength = 0.05;
  p.shearStrength = 0.08;
  return p;
}

struct Counts {
  int elastic = 0, broke = 0, yielded = 0, broken = 0, slowElastic = 0;
};

/// Random bonds: states around the strength (some beyond it), increments
/// that load, some bonds already broken, some softened.
template <class M>
Counts compareLanes(const typename M::Params& params, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(-1, 1), radius(1e-6, 1.5e-6);
  Counts n;
  for (int trial = 0; trial < 40; ++trial) {
    FrameBatch<kRun> frames;
    typename M::Coeffs coeffs[kRun];
    BondState state[kRun];
    for (std::size_t k = 0; k < kRun; ++k) {
      coeffs[k] = M::derive(params, radius(rng), radius(rng), 1e-6);
      const Real angle = 3.2 * u(rng);
      frames.nx[k] = std::cos(angle);
      frames.ny[k] = std::sin(angle);
      frames.distance[k] = 2.5e-6 * (1 + 0.01 * u(rng));
      frames.overlap[k] = 1e-8 * u(rng);
      frames.armI[k] = 1.2e-6 * (1 + 0.1 * u(rng));
      frames.armJ[k] = 1.2e-6 * (1 + 0.1 * u(rng));
      const Real scale = coeffs[k].kn > 0 ? 1 / coeffs[k].kn : 0;
      // Forces of the order of the strengths: about a third of the bonds fail.
      const Real f = 2e-3 * (1 + u(rng));
      state[k].normal = f * u(rng) * (std::is_same_v<M, ContactBond> ? 30 : 1);
      state[k].shear = f * u(rng) * (std::is_same_v<M, ContactBond> ? 30 : 1);
      if constexpr (std::is_same_v<M, ParallelBond>) state[k].moment = 2e-9 * u(rng);
      frames.dUn[k] = 2e-4 * scale * u(rng);
      frames.dUs[k] = 2e-4 * scale * u(rng);
      frames.dTheta[k] = 1e-5 * u(rng);
      if constexpr (std::is_same_v<M, SofteningBond>) {
        state[k].normal *= 0.05;
        state[k].shear *= 0.05;
        if (k % 5 == 1) {
          state[k].plasticDisp = 0.3 * coeffs[k].upMax * (1 + u(rng));
          state[k].status = BondStatus::Yielded;
        }
        if (k % 7 == 2) {  // nearly exhausted: breaks when loaded
          state[k].plasticDisp = 0.999 * coeffs[k].upMax;
          state[k].shear = 0.5 * coeffs[k].fsc * u(rng);
          state[k].status = BondStatus::Yielded;
        }
      }
      if (k % 11 == 3) state[k] = BondState{0, 0, 0, 0, 0, BondStatus::Broken};
    }
    ElasticRun<M, kRun> run;
    elasticPass<M>(run, frames, kRun, coeffs, state);
    for (std::size_t k = 0; k < kRun; ++k) {
      BondState s = state[k];
      const ContactFrame f = frames.frame(k);
      const BondStepResult r = M::step(coeffs[k], f, s);
      if (state[k].status == BondStatus::Broken) {
        EXPECT_FALSE(run.elastic[k]);
        ++n.broken;
        continue;
      }
      if (!run.elastic[k]) {
        if (r.broke) ++n.broke;
        if (r.yielded || (!r.broke && s.plasticDisp != state[k].plasticDisp)) ++n.yielded;
        if (!r.broke && s.plasticDisp == state[k].plasticDisp) ++n.slowElastic;
        continue;
      }
      ++n.elastic;
      EXPECT_FALSE(r.broke);
      EXPECT_FALSE(r.yielded);
      EXPECT_EQ(r.dissipated, 0.0);
      EXPECT_EQ(r.force.normal, run.normal[k]);
      EXPECT_EQ(r.force.shear, run.shear[k]);
      EXPECT_EQ(r.force.moment, run.moment[k]);
      BondState kept = state[k];
      M::keepElastic(kept, FrameForce{run.normal[k], run.shear[k], run.moment[k]});
      EXPECT_EQ(kept.normal, s.normal);
      EXPECT_EQ(kept.shear, s.shear);
      EXPECT_EQ(kept.moment, s.moment);
      EXPECT_EQ(kept.plasticDisp, s.plasticDisp);
      EXPECT_EQ(kept.dissipated, s.dissipated);
      EXPECT_EQ(kept.status, s.status);
      const Vec2 fj = forceOnJ(f, r.force);
      EXPECT_EQ(fj.x, run.fx[k]);
      EXPECT_EQ(fj.y, run.fy[k]);
      EXPECT_EQ(momentOnI(f, r.force), run.momentI[k]);
      EXPECT_EQ(momentOnJ(f, r.force), run.momentJ[k]);
    }
  }
  return n;
}

TEST(BondVectorPath, ParallelBondLanesEqualTheScalarLaw) {
  const Counts n = compareLanes<ParallelBond>(parallelParams(), 1);
  EXPECT_GT(n.elastic, 200);
  EXPECT_GT(n.broke, 200);
  EXPECT_GT(n.broken, 100);
}

TEST(BondVectorPath, SofteningBondLanesEqualTheScalarLaw) {
  const Counts n = compareLanes<SofteningBond>(softeningParams(), 2);
  EXPECT_GT(n.elastic, 200);
  EXPECT_GT(n.yielded, 50);
  EXPECT_GT(n.broke, 10);
  EXPECT_GT(n.slowElastic, 10);  // past the cheap test, elastic by the angle's strength
  EXPECT_GT(n.broken, 100);
}

TEST(BondVectorPath, ContactBondLanesEqualTheScalarLaw) {
  const Counts n = compareLanes<ContactBond>(contactParams(), 3);
  EXPECT_GT(n.elastic, 200);
  EXPECT_GT(n.broke, 200);
}

/// The whole stage with both paths, scattering (one thread) and into
/// records, on a warmed-up bonded strip whose bonds carry force.
template <class M>
void compareStage(World& w, BondStore<M> store) {
  for (std::size_t b = 0; b < store.size(); b += 13) store.state[b].status = BondStatus::Broken;
  for (const bool scatter : {true, false}) {
    ParticleStore pa = w.particles, pb = w.particles;
    std::vector<ForceRecord> ra(store.size() + 5), rb(store.size() + 5);
    BondStore<M> a = store, b = store;
    std::vector<Real> partial;
    const BondStageTotals ta =
        evaluateBonds<BondPath::Scalar>(a, ForceTarget(pa, ra.data(), scatter), 5, w.dt, partial);
    const BondStageTotals tb =
        evaluateBonds<BondPath::Vector>(b, ForceTarget(pb, rb.data(), scatter), 5, w.dt, partial);
    EXPECT_EQ(ta.dissipated, tb.dissipated);
    EXPECT_EQ(ta.events, tb.events);
    int broke = 0;
    for (std::size_t k = 0; k < store.size(); ++k) {
      EXPECT_EQ(a.state[k].normal, b.state[k].normal);
      EXPECT_EQ(a.state[k].shear, b.state[k].shear);
      EXPECT_EQ(a.state[k].moment, b.state[k].moment);
      EXPECT_EQ(a.state[k].plasticDisp, b.state[k].plasticDisp);
      EXPECT_EQ(a.state[k].dissipated, b.state[k].dissipated);
      EXPECT_EQ(a.state[k].status, b.state[k].status);
      broke +=
          a.state[k].status == BondStatus::Broken && store.state[k].status != a.state[k].status;
    }
    if (scatter) {
      EXPECT_GT(broke, 0);
    }
    for (std::size_t r = 0; r < ra.size(); ++r) {
      EXPECT_EQ(ra[r].fj.x, rb[r].fj.x);
      EXPECT_EQ(ra[r].fj.y, rb[r].fj.y);
      EXPECT_EQ(ra[r].mi, rb[r].mi);
      EXPECT_EQ(ra[r].mj, rb[r].mj);
    }
    for (std::size_t p = 0; p < pa.size(); ++p) {
      EXPECT_EQ(pa.force[p].x, pb.force[p].x);
      EXPECT_EQ(pa.force[p].y, pb.force[p].y);
      EXPECT_EQ(pa.moment[p], pb.moment[p]);
    }
  }
}

TEST(BondVectorPath, StageGivesTheSameBitsOnEitherPath) {
  omp_set_num_threads(1);
  World w = scenes::bondedStrip(3000, 1e-6, 1.5e-6, 2540, 0.1, 1);
  ASSERT_TRUE(initialize(w).empty());
  run(w, 300);
  BondStore<ParallelBond> pb = std::get<BondStore<ParallelBond>>(w.bonds);
  ASSERT_GT(pb.size(), 4000u);
  // The weakest tenth breaks within the step.
  for (std::size_t b = 0; b < pb.size(); b += 10)
    pb.coeffs[b].tensileForce = pb.coeffs[b].shearForce = 0;
  compareStage(w, pb);

  // The same pairs as softening bonds loaded to near their strength.
  BondStore<SofteningBond> sb;
  for (std::size_t b = 0; b < pb.size(); ++b) {
    const auto c = SofteningBond::derive(softeningParams(), w.particles.radius[pb.i[b]],
                                         w.particles.radius[pb.j[b]], 1e-6);
    sb.add(pb.tagI[b], pb.tagJ[b], pb.i[b], pb.j[b], c, 0);
    const Real f = (b % 3 == 0 ? 1.2 : 0.5) * std::min(c.fnc, c.fsc);
    sb.state[b].normal = -f * 0.6;
    sb.state[b].shear = f * 0.8;
    if (b % 7 == 0) {  // nearly exhausted
      sb.state[b].plasticDisp = 0.9999 * c.upMax;
      sb.state[b].status = BondStatus::Yielded;
    }
  }
  compareStage(w, sb);
}

}  // namespace
}  // namespace debond
